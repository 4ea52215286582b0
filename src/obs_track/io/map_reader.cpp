#include "obs_track/io/map_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "obs_track/io/did_you_mean.hpp"
#include "obs_track/io/yaml_numbers.hpp"

namespace obs_track::io {
namespace {

// " > 0" or " >= 0" for a range starting at 0, else the whole range: what a list of the wrong
// length is expected to hold, and what a value below 0 missed.
std::string lower_text(Range range) {
  if (range.min == -range.max) return "";  // symmetric: any sign
  if (range.min != 0.0) return range.text();
  return range.min_open ? " > 0" : " >= 0";
}

// "a number in (0, 100] (why)" for `value` outside `range`. A value below a lower end of 0 is
// told only that end (its reason is the upper end's).
std::string number_in(Range range, double value) {
  const bool below = range.min_open ? value <= range.min : value < range.min;
  if (below && range.min == 0.0 && *range.why) return "a number" + lower_text(range);
  std::string text = "a number" + range.text();
  if (*range.why) text += std::string(" (") + range.why + ")";
  return text;
}

}  // namespace

MapReader::MapReader(Diagnostics& diagnostics, const YAML::Node& map, std::string path, YAML::Mark mark)
    : diagnostics_(&diagnostics), path_(std::move(path)), mark_(mark) {
  if (!map.IsMap()) return;
  for (auto it = map.begin(); it != map.end(); ++it) {
    entries_.push_back({it->first.IsScalar() ? it->first.Scalar() : std::string(), it->first, it->second});
  }
}

std::string MapReader::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const MapReader::Entry* MapReader::find(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  for (const Entry& entry : entries_)
    if (!entry.key.empty() && entry.key == key) return &entry;
  return nullptr;
}

// A key with no value ("gamma:") has a null node whose mark is the next token, often on the
// next line: point at the key instead.
YAML::Mark MapReader::mark_of(const Entry& entry) const {
  return entry.value.IsNull() ? entry.key_node.Mark() : entry.value.Mark();
}

bool MapReader::has(std::string_view key) { return find(key) != nullptr; }

void MapReader::fail(const std::string& path, const YAML::Mark& mark, std::string_view expectation,
                     const YAML::Node& got) {
  diagnostics_->report(path, mark, path + ": expected " + std::string(expectation) + ", got " + describe(got));
}

// Three checks in turn, each with its own message: is it a number at all, is it finite, is it
// in range.
std::optional<double> MapReader::check_real(const YAML::Node& node, const std::string& path,
                                            const YAML::Mark& mark, Range range) {
  const std::optional<double> value =
      node.IsScalar() && !is_quoted(node) ? parse_real(node.Scalar()) : std::nullopt;
  if (!value) {
    fail(path, mark, "a number", node);
  } else if (!std::isfinite(*value)) {
    fail(path, mark, "a finite number", node);
  } else if (!range.contains(*value)) {
    // A range with only the magnitude bound says so apart from its lower end.
    const bool lower_ok = range.min_open ? *value > range.min : *value >= range.min;
    if (range.magnitude_bound_only() && std::abs(*value) > kMaxMagnitude && (lower_ok || range.min == -kMaxMagnitude)) {
      fail(path, mark, "a number" + range.text() + " of magnitude at most 1e9 (beyond it the models' products overflow)",
           node);
    } else {
      fail(path, mark, number_in(range, *value), node);
    }
  } else {
    return value;
  }
  return std::nullopt;
}

void MapReader::note_real(const std::string& path, Range range) {
  if (!numeric_keys_) return;
  numeric_keys_->push_back({path, false, range.min, range.max, range.min_open, range.max_open, "", ""});
}

void MapReader::real(std::string_view key, double& out, Range range) {
  note_real(path_of(key), range);
  const Entry* entry = find(key);
  if (!entry) return;
  if (auto value = check_real(entry->value, path_of(key), mark_of(*entry), range)) out = *value;
}

void MapReader::reals(std::string_view key, std::span<double> out, Range range) {
  for (std::size_t i = 0; i < out.size(); ++i) note_real(path_of(key) + "[" + std::to_string(i) + "]", range);
  const Entry* entry = find(key);
  if (!entry) return;
  const std::string path = path_of(key);
  const YAML::Node& list = entry->value;
  if (!list.IsSequence() || list.size() != out.size()) {
    const std::string count = std::to_string(out.size());
    fail(path, mark_of(*entry), "a list of " + count + " numbers" + lower_text(range), list);
    return;
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    if (auto value = check_real(list[i], item_path, list[i].Mark(), range)) out[i] = *value;
  }
}

template <class Int>
void MapReader::integer(std::string_view key, Int& out, Int min, Int max) {
  if (numeric_keys_)
    numeric_keys_->push_back({path_of(key), true, static_cast<double>(min), static_cast<double>(max), false, false,
                              std::to_string(min), std::to_string(max)});
  const Entry* entry = find(key);
  if (!entry) return;
  const std::string path = path_of(key);
  const YAML::Node& node = entry->value;
  const YAML::Mark mark = mark_of(*entry);
  const bool literal = node.IsScalar() && !is_quoted(node) && is_integer_literal(node.Scalar());
  if (!literal) return fail(path, mark, "an integer", node);
  const std::optional<Int> value = parse_integer<Int>(node.Scalar());
  const std::string from_to = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  // Without an upper bound of its own, the range reads "an integer >= MIN", except for a
  // literal too large for Int, which is above every allowed value.
  const bool bounded = max < std::numeric_limits<Int>::max();
  if (!value && node.Scalar().front() != '-') return fail(path, mark, from_to, node);
  if (!value || *value < min || *value > max) {
    return fail(path, mark, bounded ? from_to : "an integer >= " + std::to_string(min), node);
  }
  out = *value;
}

template void MapReader::integer<int>(std::string_view, int&, int, int);
template void MapReader::integer<long>(std::string_view, long&, long, long);
template void MapReader::integer<std::uint64_t>(std::string_view, std::uint64_t&, std::uint64_t, std::uint64_t);

void MapReader::boolean(std::string_view key, bool& out) {
  const Entry* entry = find(key);
  if (!entry) return;
  const YAML::Node& node = entry->value;
  const std::optional<bool> value = node.IsScalar() && !is_quoted(node) ? parse_boolean(node.Scalar()) : std::nullopt;
  if (!value) return fail(path_of(key), mark_of(*entry), "true or false", node);
  out = *value;
}

void MapReader::text(std::string_view key, std::string& out) {
  const Entry* entry = find(key);
  if (!entry) return;
  if (!entry->value.IsScalar()) return fail(path_of(key), mark_of(*entry), "text", entry->value);
  out = entry->value.Scalar();
}

void MapReader::points(std::string_view key, std::vector<std::array<double, 2>>& out, std::size_t min_count) {
  const Entry* entry = find(key);
  if (!entry) return;
  const std::string path = path_of(key);
  const YAML::Node& list = entry->value;
  const std::string expected = "a list of at least " + std::to_string(min_count) + " points [x, y]";
  if (!list.IsSequence() || list.size() < min_count) return fail(path, mark_of(*entry), expected, list);
  std::vector<std::array<double, 2>> read(list.size());
  bool ok = true;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    const YAML::Node& point = list[i];
    if (!point.IsSequence() || point.size() != 2) {
      fail(item_path, point.Mark(), "a point [x, y]", point);
      ok = false;
      continue;
    }
    for (std::size_t j = 0; j < 2; ++j) {
      const std::optional<double> value =
          check_real(point[j], item_path + "[" + std::to_string(j) + "]", point[j].Mark(), Range::any);
      if (value) read[i][j] = *value; else ok = false;
    }
  }
  if (ok) out = std::move(read);
}

bool MapReader::choose(std::string_view key, const std::vector<std::string>& names, std::size_t& index) {
  const Entry* entry = find(key);
  if (!entry) return true;
  const YAML::Node& node = entry->value;
  if (node.IsScalar()) {
    const auto match = std::find(names.begin(), names.end(), node.Scalar());
    if (match != names.end()) {
      index = static_cast<std::size_t>(match - names.begin());
      return true;
    }
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "'" : ", '") + name + "'";
  const std::string path = path_of(key);
  std::string message = path + ": expected " + (names.size() == 1 ? "" : "one of ") + list + ", got " + describe(node);
  if (node.IsScalar()) {
    if (auto match = closest_match(node.Scalar(), names)) message += " (did you mean '" + *match + "'?)";
  }
  diagnostics_->report(path, mark_of(*entry), message);
  return false;
}

std::optional<MapReader> MapReader::section(std::string_view key) {
  const Entry* entry = find(key);
  if (entry && !entry->value.IsMap() && !entry->value.IsNull()) {
    fail(path_of(key), mark_of(*entry), "a map", entry->value);
    return std::nullopt;
  }
  MapReader child = entry ? MapReader(*diagnostics_, entry->value, path_of(key), entry->key_node.Mark())
                          : MapReader(*diagnostics_, YAML::Node(), path_of(key), mark_);
  child.limit_policy_ = limit_policy_;
  child.numeric_keys_ = numeric_keys_;
  return child;
}

std::optional<MapReader> MapReader::lookup(std::string_view key) const {
  for (const Entry& entry : entries_) {
    if (entry.key.empty() || entry.key != key) continue;
    if (!entry.value.IsMap() && !entry.value.IsNull()) return std::nullopt;
    MapReader child(*diagnostics_, entry.value, path_of(key), entry.key_node.Mark());
    child.limit_policy_ = limit_policy_;
    return child;
  }
  MapReader child(*diagnostics_, YAML::Node(), path_of(key), mark_);
  child.limit_policy_ = limit_policy_;
  return child;
}

void MapReader::report_expected(std::string_view key, std::string_view expectation) {
  for (const Entry& entry : entries_)
    if (entry.key == key) return fail(path_of(key), mark_of(entry), expectation, entry.value);
}

bool MapReader::refused(std::string_view key) const { return diagnostics_->has_problem_at(path_of(key)); }

void MapReader::report(std::string_view key, std::string_view message) {
  for (const Entry& entry : entries_)
    if (entry.key == key) return diagnostics_->report(path_of(key), mark_of(entry), message);
  diagnostics_->report(path_of(key), mark_, message);
}

void MapReader::keys_depend_on(std::string setting, std::vector<KeysUnder> others) {
  setting_ = std::move(setting);
  others_ = std::move(others);
}

void MapReader::finish() {
  for (std::size_t i = 0; i < entries_.size(); ++i) report_key_problems(i);
}

void MapReader::report_key_problems(std::size_t index) {
  const Entry& entry = entries_[index];
  const YAML::Mark mark = entry.key_node.Mark();
  if (entry.key.empty()) {
    const std::string where = path_.empty() ? "at the top level" : "in '" + path_ + "'";
    diagnostics_->report(path_, mark, "expected a key name " + where + ", got " + describe(entry.key_node));
    return;
  }
  const std::string path = path_of(entry.key);
  for (std::size_t i = 0; i < index; ++i) {
    if (entries_[i].key != entry.key) continue;
    const YAML::Mark first = entries_[i].key_node.Mark();
    const std::string line = first.is_null() ? "" : " (first given at line " + std::to_string(first.line + 1) + ")";
    diagnostics_->report(path, mark, "duplicate key '" + path + "'" + line);
    return;
  }
  if (accept_all_ || std::find(known_.begin(), known_.end(), entry.key) != known_.end()) return;
  diagnostics_->report(path, mark, unknown_key_message(path, entry.key));
}

// "unknown key 'noise.heading_std' for vehicle.type glider (it is for vehicle.type unicycle;
// valid here: seed, range_std, ...)".
std::string MapReader::unknown_key_message(const std::string& path, const std::string& key) const {
  std::string message = "unknown key '" + path + "'";
  if (!setting_.empty()) message += " for " + setting_;
  std::string valid_under;
  for (const KeysUnder& other : others_) {
    if (std::find(other.keys.begin(), other.keys.end(), key) == other.keys.end()) continue;
    valid_under += (valid_under.empty() ? "it is for " : ", ") + other.setting;
  }
  if (!valid_under.empty()) valid_under += "; ";
  return message + " (" + valid_under + suggestion(key, known_) + ")";
}

}  // namespace obs_track::io
