// scenario_to_yaml (declared in scenario_loader.hpp): the resolved scenario written back.
// Written by hand rather than with YAML::Emitter, for the layout (sections, flow lists) and the
// number format; the keys and their order are their declarations' (scenario/scenario_keys.hpp).
// The same declarations give `obs_track keys` (declared_keys) and configs/*.yaml
// (default_config), the defaults with their units, ranges and meanings as comments.

#include <charconv>
#include <limits>
#include <optional>
#include <filesystem>
#include <vector>
#include <array>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include "obs_track/io/declared_keys.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/team_reader.hpp"
#include "obs_track/scenario/scenario_keys.hpp"

#ifndef OBS_TRACK_VERSION
#define OBS_TRACK_VERSION "unknown"
#endif

namespace obs_track::io {
namespace {

// The shortest text that reads back as the same double (0.2, not 0.20000000000000001).
std::string real(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  // Keep it a YAML float, not an integer, so the type is obvious to a reader.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string reals(std::span<const double> values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ", ") + real(values[i]);
  return text + "]";
}

// Double-quoted YAML, so any name (one reading like a number, or holding ": ") stays text.
std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A comment ends at the line's end: a control character in `text` (a newline in a path, say)
// would let the rest be read as YAML.
std::string one_line(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return out;
}

// Block-style YAML, one "key: value" per line, sections indented by two spaces.
// With a comment, the line is padded so that comments start in one column (the configs').
class Writer {
 public:
  void line(std::string_view key, std::string_view value, std::string_view note = {}) {
    std::string text(2 * depth_, ' ');
    text.append(key).append(":");
    if (!value.empty()) text.append(" ").append(value);
    if (!note.empty()) {
      text.append(text.size() < kCommentColumn ? kCommentColumn - text.size() : 1, ' ');
      text.append("# ").append(one_line(note));
    }
    text_.append(text).append("\n");
  }
  void open(std::string_view key, std::string_view note = {}) {
    line(key, "", note);
    ++depth_;
  }
  void close() { --depth_; }
  void comment(std::string_view text) { text_.append("# ").append(one_line(text)).append("\n"); }
  void blank() { text_.append("\n"); }
  std::size_t depth() const { return depth_; }
  std::size_t size() const { return text_.size(); }
  void truncate(std::size_t size) { text_.resize(size); }
  std::string take() { return std::move(text_); }

 private:
  static constexpr std::size_t kCommentColumn = 30;
  std::string text_;
  std::size_t depth_ = 0;
};

std::string boolean(bool value) { return value ? "true" : "false"; }

std::string point_list(const std::vector<std::array<double, 2>>& v) {
  std::string text = "[";
  for (std::size_t i = 0; i < v.size(); ++i) text += (i == 0 ? "" : ", ") + reals(v[i]);
  return text + "]";
}

// "(0, 100]", ">= 0", "any": a range as the reference and the configs print it.
std::string range_text(const KeyRange& range) {
  std::string text = range.text();
  if (text.empty()) return "any";
  if (text.rfind(" in ", 0) == 0) return text.substr(4);
  return text.substr(1);
}

// A range with its reason, "(0, 100]: m/s: a hundred metres a second is no tracker".
std::string range_with_reason(const KeyRange& range) {
  std::string text = range_text(range);
  if (*range.why) text += std::string(": ") + range.why;
  return text;
}

template <class Int>
std::string integer_range(Int min, Int max) {
  if (min == max) return std::to_string(min);
  if (max == std::numeric_limits<Int>::max()) return "integer >= " + std::to_string(min);
  return "integer from " + std::to_string(min) + " to " + std::to_string(max);
}

template <class Enum, std::size_t N>
std::string choice_range(const std::array<Enum, N>& allowed) {
  std::string text = "one of ";
  for (std::size_t i = 0; i < N; ++i) text += (i == 0 ? "" : ", ") + std::string(to_string(allowed[i]));
  return text;
}

// "unit, meaning (range)": a key's comment in the configs.
std::string note(const char* unit, const char* meaning, const std::string& range) {
  std::string text;
  if (unit && std::string_view(unit) != "-") text += std::string(unit) + ", ";
  return text + meaning + " (" + range + ")";
}

// Writes the declared keys, each as "key: value" in its own format; with `annotate`, each with
// its unit, meaning and range as a comment (configs/*.yaml). A section that writes no key (the
// `fault` section when no fault is set) is left out.
struct KeyWriter {
  Writer& out;
  bool annotate = false;

  void line(const char* key, const std::string& value, const std::string& comment) {
    out.line(key, value, annotate ? std::string_view(comment) : std::string_view());
  }
  void real(const char* key, double v, const KeyRange& r, const char* unit, const char* meaning) {
    line(key, obs_track::io::real(v), note(unit, meaning, range_text(r)));
  }
  template <std::size_t N>
  void reals(const char* key, const std::array<double, N>& v, const KeyRange& r, const char* unit, const char* meaning) {
    line(key, obs_track::io::reals(v), note(unit, meaning, "each " + range_text(r)));
  }
  void optional_real(const char* key, const std::optional<double>& v, const KeyRange& r, const char* unit,
                     const char* meaning) {
    if (v) real(key, *v, r, unit, meaning);
  }
  template <class Int>
  void integer(const char* key, Int v, Int min, Int max, const char* unit, const char* meaning) {
    line(key, std::to_string(v), note(unit, meaning, integer_range(min, max)));
  }
  void boolean(const char* key, bool v, const char* meaning) { line(key, obs_track::io::boolean(v), note("-", meaning, "true or false")); }
  void text(const char* key, const std::string& v, const char* meaning) {
    line(key, obs_track::io::quoted(std::string_view(v)), note("-", meaning, "text"));
  }
  void points(const char* key, const std::vector<std::array<double, 2>>& v, std::size_t min_count, const char* unit,
              const char* meaning) {
    line(key, point_list(v), note(unit, meaning, "at least " + std::to_string(min_count) + " points"));
  }
  template <class Enum, std::size_t N>
  void choice(const char* key, Enum v, const std::array<Enum, N>& allowed, const char* meaning) {
    line(key, to_string(v), note("-", meaning, choice_range(allowed)));
  }
  template <class Enum, std::size_t N, class F>
  void variant(const char* key, Enum v, const std::array<Enum, N>& allowed, const char* meaning, F&& declare) {
    choice(key, v, allowed, meaning);
    declare(*this);
  }
  template <class F>
  void section(const char* key, const char* meaning, F&& declare) {
    const std::size_t before = out.size();
    if (annotate && out.depth() == 0) out.blank();
    const std::size_t start = out.size();
    out.open(key, annotate ? meaning : "");
    const std::size_t opened = out.size();
    declare(*this);
    out.close();
    if (out.size() == opened) out.truncate(before);  // nothing inside
    (void)start;
  }
};

// The scenario as written: the recorded track's file as the absolute path that was read, so that
// the resolved scenario runs from anywhere.
Scenario as_written(const Scenario& s) {
  Scenario copy = s;
  if (copy.target.type != TargetKind::recorded) return copy;
  RecordedTrackParams& recorded = copy.target.as<RecordedTrackParams>();
  if (!recorded.resolved.empty()) {
    recorded.file = std::filesystem::absolute(recorded.resolved).lexically_normal().string();
  }
  if (recorded.track) recorded.file_sha256 = recorded.track->sha256;  // the content read, not only its name
  return copy;
}

}  // namespace

namespace {

std::string tracker_list(const std::vector<int>& trackers) {
  std::string text = "[";
  for (std::size_t i = 0; i < trackers.size(); ++i) text += (i == 0 ? "" : ", ") + std::to_string(trackers[i] + 1);
  return text + "]";
}

// A tracker's entry: its whole resolved scenario but the team's keys (team_reader.hpp) and the
// seed, as a list item. Read back over the top level, every key is the entry's own.
std::string tracker_entry(const Scenario& tracker, const std::vector<int>& hears, const std::vector<int>& follows,
                          const std::vector<int>& ranges_to) {
  Writer out;
  Scenario written = as_written(tracker);
  KeyWriter keys{out};
  declare_scenario_keys(keys, written);
  const std::string full = out.take();
  std::string entry = "  - hears: " + tracker_list(hears) + "\n    follows: " + tracker_list(follows) +
                      "\n    ranges_to: " + tracker_list(ranges_to) + "\n";
  bool skipping = false, in_noise = false;
  std::size_t start = 0;
  while (start < full.size()) {
    const std::size_t end = full.find('\n', start);
    const std::string line = full.substr(start, end - start);
    start = end == std::string::npos ? full.size() : end + 1;
    if (!line.empty() && line[0] != ' ') {
      const std::string key = line.substr(0, line.find(':'));
      skipping = false;
      for (const char* team_key : kTeamOnlyKeys) skipping = skipping || key == team_key;
      in_noise = key == "noise";
    }
    if (skipping || (in_noise && line.rfind("  seed:", 0) == 0)) continue;
    entry += "    " + line + "\n";
  }
  return entry;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  Writer out;
  out.comment("Resolved by obs_track " OBS_TRACK_VERSION ": every setting written out, so loading this file gives the same scenario.");
  if (!s.source_path.empty())
    out.comment("From: " + s.source_path + (s.source_sha256.empty() ? "" : " (SHA-256 " + s.source_sha256 + ")"));
  Scenario written = as_written(s);
  KeyWriter keys{out};
  declare_scenario_keys(keys, written);
  if (!s.is_team()) return out.take();
  // A team: the team's settings, then each tracker in full (docs/model/teams.md, "The file").
  keys.section("team", "", [&](auto& k) { declare_keys(k, written.team); });
  std::string text = out.take() + "trackers:\n";
  for (std::size_t i = 0; i < s.trackers.size(); ++i)
    text += tracker_entry(s.trackers[i], s.team.hears[i], s.team.follows[i],
                          i < s.team.ranges_to.size() ? s.team.ranges_to[i] : std::vector<int>{});
  return text;
}

std::string default_config(VehicleKind vehicle) {
  Writer out;
  out.comment(std::string("obs_track scenario: every key of vehicle.type ") + to_string(vehicle) +
              " at its built-in default, with its unit, meaning and allowed range.");
  out.comment("Generated by `obs_track keys --config " + std::string(to_string(vehicle)) +
              "` from the keys' declarations (scenario/scenario_keys.hpp); do not edit.");
  out.comment("Copy it and change what you need; a key left out takes the value shown here. The reference:");
  out.comment("docs/reference/scenario-keys.md; the settings and why: docs/model/settings.md. Notation as in the paper:");
  out.comment("x_r = x - x_ta, y_r = y - y_ta (tracker minus target), tau_e = (x_r, y_r).");
  out.comment("Check a file with `obs_track validate FILE`; override a key with --set key.path=value.");
  out.blank();
  Scenario defaults = default_scenario(vehicle);
  defaults.name = to_string(vehicle);
  KeyWriter keys{out, true};
  declare_scenario_keys(keys, defaults);
  return out.take();
}

namespace {

// Lists each declaration of one vehicle's scenario with its default (formatted as the resolved
// scenario writes it); a variant's keys are listed for each of its values.
struct KeyLister {
  std::string vehicle, where, prefix;  // `where`: the section label
  std::vector<DeclaredKey>& out;

  void add(const char* key, std::string value, const char* unit, std::string range, const char* meaning) {
    // A top-level key is its own section in the listing.
    out.push_back({vehicle, where.empty() ? std::string(key) : where, prefix + key, std::move(value), unit,
                   std::move(range), meaning});
  }
  void real(const char* key, double v, const KeyRange& r, const char* unit, const char* meaning) {
    add(key, obs_track::io::real(v), unit, range_with_reason(r), meaning);
  }
  template <std::size_t N>
  void reals(const char* key, const std::array<double, N>& v, const KeyRange& r, const char* unit, const char* meaning) {
    add(key, obs_track::io::reals(v), unit, "each " + range_with_reason(r), meaning);
  }
  void optional_real(const char* key, const std::optional<double>& v, const KeyRange& r, const char* unit,
                     const char* meaning) {
    add(key, v ? obs_track::io::real(*v) : "(none)", unit, range_with_reason(r), meaning);
  }
  template <class Int>
  void integer(const char* key, Int v, Int min, Int max, const char* unit, const char* meaning) {
    add(key, std::to_string(v), unit, integer_range(min, max), meaning);
  }
  void boolean(const char* key, bool v, const char* meaning) { add(key, obs_track::io::boolean(v), "-", "true or false", meaning); }
  void text(const char* key, const std::string& v, const char* meaning) {
    add(key, v.empty() ? "(none)" : obs_track::io::quoted(std::string_view(v)), "-", "text", meaning);
  }
  void points(const char* key, const std::vector<std::array<double, 2>>& v, std::size_t min_count, const char* unit,
              const char* meaning) {
    add(key, point_list(v), unit, "at least " + std::to_string(min_count) + " points", meaning);
  }
  template <class Enum, std::size_t N>
  void choice(const char* key, Enum v, const std::array<Enum, N>& allowed, const char* meaning) {
    add(key, to_string(v), "-", choice_range(allowed), meaning);
  }
  template <class Enum, std::size_t N, class F>
  void variant(const char* key, Enum& v, const std::array<Enum, N>& allowed, const char* meaning, F&& declare) {
    choice(key, v, allowed, meaning);
    const Enum chosen = v;
    for (Enum value : allowed) {
      v = value;
      KeyLister sub{vehicle, where + " (" + key + ": " + to_string(value) + ")", prefix, out};
      declare(sub);
    }
    v = chosen;
  }
  template <class F>
  void section(const char* key, const char* meaning, F&& declare) {
    out.push_back({vehicle, where.empty() ? std::string(key) : where, prefix + key, "", "-", "section", meaning});
    KeyLister sub{vehicle, where.empty() ? std::string(key) : where, prefix + key + ".", out};
    declare(sub);
  }
};

}  // namespace

std::vector<DeclaredKey> declared_keys() {
  std::vector<DeclaredKey> out;
  for (VehicleKind vehicle : kVehicleKinds) {
    Scenario defaults = default_scenario(vehicle);
    KeyLister lister{to_string(vehicle), "", "", out};
    declare_scenario_keys(lister, defaults);
    // A team's own keys (a scenario with `trackers:`, docs/model/teams.md); each entry of
    // `trackers:` takes the keys above, and `hears`, `follows` and `ranges_to`.
    lister.section("team",
                   "a team's settings, in a scenario with `trackers:` (a list of trackers, each the keys above over "
                   "the top level's, and `hears`, `follows` and `ranges_to`: lists of tracker numbers; docs/model/teams.md)",
                   [&](auto& k) { declare_keys(k, defaults.team); });
  }
  return out;
}

}  // namespace obs_track::io
