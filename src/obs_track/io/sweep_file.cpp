#include "obs_track/io/sweep_file.hpp"
#include "obs_track/math/text_excerpt.hpp"
#include "obs_track/io/yaml_syntax.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"
#include "obs_track/io/map_reader.hpp"
#include "obs_track/io/overrides.hpp"
#include "obs_track/io/scenario_loader.hpp"

namespace obs_track::sweep {

const char* to_string(SeedMode mode) { return mode == SeedMode::common ? "common" : "per_run"; }

namespace {

// What a POSIX file system names (NAME_MAX, PATH_MAX on Linux).
constexpr std::size_t kMaxFileNameBytes = 255;
constexpr std::size_t kMaxPathBytes = 4095;

namespace fs = std::filesystem;

std::optional<std::uint64_t> parse_uint(std::string_view s) {
  std::uint64_t v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// The parts of the file that are not plain typed fields: set, seeds, axes.
class SpecReader {
 public:
  SpecReader(io::Diagnostics& diagnostics, std::string file) : diagnostics_(diagnostics), file_(std::move(file)) {}

  void seeds(const YAML::Node& node, SweepSpec& spec) {
    const auto parsed = node.IsScalar() && !io::is_quoted(node) ? parse_seeds(node.Scalar()) : std::nullopt;
    if (!parsed) {
      report(node, "seeds: expected an integer N or a range A-B with 0 <= A <= B <= 18446744073709551615 (at most " + std::to_string(kMaxSeeds) + " seeds), got " +
                       io::describe(node));
      return;
    }
    spec.seeds = *parsed;
  }

  void settings(const YAML::Node& node, SweepSpec& spec) {
    if (node.IsNull()) return;
    if (!node.IsMap()) return report(node, "set: expected a map of scenario keys to values, got " + io::describe(node));
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string where = "set";
      if (!key_ok(it->first, where)) continue;
      const std::string text = io::override_text(it->second);
      if (!one_line(it->second, text, "set." + it->first.Scalar())) continue;
      spec.settings.push_back({it->first.Scalar(), {text, location(file_, it->second.Mark())}});
    }
  }

  void axes(const YAML::Node& node, SweepSpec& spec) {
    if (node.IsNull()) return;
    if (!node.IsSequence()) {
      return report(node, "axes: expected a list of axes ('- KEY: [values]' or '- zip: {KEY: [values], ...}'), got " +
                              io::describe(node));
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node item = node[i];
      const std::string where = "axes[" + std::to_string(i) + "]";
      if (!item.IsMap() || item.size() != 1) {
        report(item, where + ": expected one 'KEY: [values]' or 'zip: {KEY: [values], ...}', got " + io::describe(item));
        continue;
      }
      const auto entry = item.begin();
      Axis axis;
      if (entry->first.IsScalar() && entry->first.Scalar() == "zip") {
        if (!entry->second.IsMap() || entry->second.size() < 1) {
          report(entry->second, where + ".zip: expected a map of scenario keys to lists of values, got " +
                                    io::describe(entry->second));
          continue;
        }
        for (auto z = entry->second.begin(); z != entry->second.end(); ++z)
          if (auto kv = key_values(z->first, z->second, where + ".zip", false)) axis.keys.push_back(std::move(*kv));
        if (axis.keys.size() != entry->second.size()) continue;
        for (const KeyValues& kv : axis.keys) {
          if (kv.values.size() == axis.keys.front().values.size()) continue;
          report(entry->second, where + ".zip: expected lists of equal length (zipped keys vary together), got " +
                                    std::to_string(axis.keys.front().values.size()) + " values for '" +
                                    axis.keys.front().key + "' and " + std::to_string(kv.values.size()) + " for '" +
                                    kv.key + "'");
          axis.keys.clear();
          break;
        }
        // A zipped key may repeat a value (cbf at several gains), a whole tuple may not.
        std::set<std::vector<std::string>> tuples;
        for (std::size_t v = 0; v < axis.size(); ++v) {
          std::vector<std::string> tuple;
          for (const KeyValues& kv : axis.keys) tuple.push_back(kv.values[v].text);
          if (tuples.insert(tuple).second) continue;
          report(entry->second, where + ".zip: the values at position " + std::to_string(v + 1) +
                                    " repeat an earlier combination");
          axis.keys.clear();
          break;
        }
      } else if (auto kv = key_values(entry->first, entry->second, where)) {
        axis.keys.push_back(std::move(*kv));
      }
      if (!axis.keys.empty()) spec.axes.push_back(std::move(axis));
    }
  }

 private:
  void report(const YAML::Node& node, const std::string& message) {
    diagnostics_.report_in_file(node.Mark(), message);
  }

  // A value's text goes into run directory names, plan.csv, runs.csv and --set arguments: a
  // comma, a quote or a slash is quoted or replaced there, but a line break or another control
  // character would split a CSV line (or a message), so it is refused here.
  bool one_line(const YAML::Node& node, const std::string& text, const std::string& where) {
    for (char c : text) {
      if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) continue;
      report(node, where + ": expected a value without line breaks or control characters (values become file "
                           "names and CSV fields)");
      return false;
    }
    return true;
  }

  // A scenario key as a dotted path, given once in the whole file; the seed has its own axis.
  bool key_ok(const YAML::Node& key, const std::string& where) {
    if (key.IsScalar() && !one_line(key, key.Scalar(), where)) return false;
    if (!key.IsScalar() || key.Scalar().empty()) {
      report(key, where + ": expected a scenario key such as noise.range_std, got " + io::describe(key));
      return false;
    }
    const std::string& k = key.Scalar();
    if (k == "noise.seed") {
      report(key, where + ": noise.seed cannot be set or varied here; use 'seeds: A-B' (and seed_mode)");
      return false;
    }
    if (k == "schema_version") {
      report(key, where + ": schema_version belongs to the base scenario");
      return false;
    }
    if (!seen_.insert(k).second) {
      report(key, where + ": the key '" + k + "' is already set or varied above (each key once)");
      return false;
    }
    return true;
  }

  // `distinct`: each value once (a single-key axis; a zipped key's values need not be).
  std::optional<KeyValues> key_values(const YAML::Node& key, const YAML::Node& values, const std::string& where,
                                      bool distinct_values = true) {
    if (!key_ok(key, where)) return std::nullopt;
    if (!values.IsSequence() || values.size() == 0) {
      report(values, where + "." + key.Scalar() + ": expected a non-empty list of values, got " + io::describe(values));
      return std::nullopt;
    }
    KeyValues kv{key.Scalar(), {}};
    std::set<std::string> distinct;
    for (std::size_t i = 0; i < values.size(); ++i) {
      ValueText v{io::override_text(values[i]), location(file_, values[i].Mark())};
      if (!one_line(values[i], v.text, where + "." + key.Scalar())) return std::nullopt;
      if (!distinct.insert(v.text).second && distinct_values) {
        report(values[i], where + "." + key.Scalar() + ": the value " + io::describe(values[i]) + " is listed twice");
        return std::nullopt;
      }
      kv.values.push_back(std::move(v));
    }
    return kv;
  }

  io::Diagnostics& diagnostics_;
  std::string file_;
  std::set<std::string> seen_;
};

std::optional<YAML::Node> parse_sweep_document(const std::string& text, io::Diagnostics& diagnostics) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diagnostics.report_in_file(e.mark, io::yaml_syntax_problem(e));
    return std::nullopt;
  }
  if (!root.IsMap()) {
    diagnostics.report_in_file(root.Mark(), "expected a map with sweep_version, base and axes, got " + io::describe(root));
    return std::nullopt;
  }
  return root;
}

void read_spec(const YAML::Node& root, io::Diagnostics& diagnostics, SweepSpec& spec) {
  io::MapReader reader(diagnostics, root, "", root.Mark());
  int version = 0;
  if (!reader.has("sweep_version")) reader.report("sweep_version", "sweep_version: missing (expected 'sweep_version: 1')");
  reader.integer("sweep_version", version, 1, 1);
  reader.text("name", spec.name);
  std::string base;
  if (!reader.has("base")) reader.report("base", "base: missing (expected the path of the base scenario)");
  reader.text("base", base);
  // The name and the base path are printed and written into messages and run directories as
  // they are: a line break or another control character there is refused, as in a value.
  for (const auto& [key, text] : {std::pair<const char*, std::string*>{"name", &spec.name}, {"base", &base}}) {
    if (std::none_of(text->begin(), text->end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
      continue;
    reader.report(key, std::string(key) + ": expected text without line breaks or control characters");
    text->clear();
  }
  // An empty base (`base: ""`, or a tag with no text) names no file: say so at the key, not later
  // as a file without a name (found by the sweep fuzzer).
  if (reader.has("base") && base.empty() && diagnostics.empty())
    reader.report("base", "base: expected the path of the base scenario, got an empty text");
  if (!base.empty()) spec.base_path = (fs::path(spec.path).parent_path() / base).lexically_normal().string();
  // A name no file system holds (a component over NAME_MAX, a path over PATH_MAX) is the sweep
  // file's problem, said at its key, not a failed read of a file named at length (found by the
  // sweep fuzzer: "File name too long", with the name).
  if (!spec.base_path.empty()) {
    std::size_t longest = 0;
    for (const fs::path& part : fs::path(spec.base_path)) longest = std::max(longest, part.native().size());
    if (longest > kMaxFileNameBytes || spec.base_path.size() > kMaxPathBytes) {
      reader.report("base", "base: expected the path of a file (names of at most " + std::to_string(kMaxFileNameBytes) +
                                " bytes, a path of at most " + std::to_string(kMaxPathBytes) + "), got " +
                                quoted_excerpt(base) + " (a name of " + std::to_string(longest) + " bytes)");
      spec.base_path.clear();
    }
  }
  reader.choice("seed_mode", spec.seed_mode, std::array{SeedMode::common, SeedMode::per_run});
  reader.boolean("timeseries", spec.timeseries);
  SpecReader parts(diagnostics, spec.path);
  if (reader.has("set")) parts.settings(root["set"], spec);
  if (reader.has("seeds")) parts.seeds(root["seeds"], spec);
  if (reader.has("axes")) parts.axes(root["axes"], spec);
  reader.finish();
}

SweepSpec spec_from_text(const std::optional<std::string>& text, const std::string& path, io::Diagnostics& diagnostics) {
  SweepSpec spec;
  spec.path = path;
  spec.name = fs::path(path).stem().string();
  if (text)
    if (const std::optional<YAML::Node> root = parse_sweep_document(*text, diagnostics)) read_spec(*root, diagnostics, spec);
  if (!diagnostics.empty()) throw io::ScenarioError(diagnostics.messages());
  return spec;
}

}  // namespace

std::optional<std::vector<std::uint64_t>> parse_seeds(const std::string& text) {
  const auto dash = text.find('-');
  const auto a = parse_uint(std::string_view(text).substr(0, dash));
  const auto b = dash == std::string::npos ? a : parse_uint(std::string_view(text).substr(dash + 1));
  if (!a || !b || *b < *a || *b - *a >= kMaxSeeds) return std::nullopt;
  // Counted, not compared: "A <= B" as the loop's condition never ends when B is 2^64 - 1.
  const std::uint64_t count = *b - *a + 1;
  std::vector<std::uint64_t> seeds;
  seeds.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) seeds.push_back(*a + i);
  return seeds;
}

SweepSpec load_sweep_spec(const std::string& path) {
  io::Diagnostics diagnostics(path);
  const std::optional<std::string> text = io::read_input_text(path, diagnostics, "the sweep file");
  return spec_from_text(text, path, diagnostics);
}

SweepSpec load_sweep_spec_text(const std::string& text, const std::string& path) {
  io::Diagnostics diagnostics(path);
  return spec_from_text(text, path, diagnostics);
}

}  // namespace obs_track::sweep
