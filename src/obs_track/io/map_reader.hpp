#pragma once
// Reading one map of a scenario file, strictly. yaml-cpp alone reports a missing key as
// "bad conversion" at line 0 and ignores unknown keys; a MapReader instead knows its dotted
// path, reads typed fields with range checks, reports each problem with the key path and
// position, and at the end reports every key the schema never asked for as unknown (with a
// "did you mean"). Problems are collected in a Diagnostics, so one pass finds them all.

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"
#include "obs_track/scenario/key_range.hpp"
#include "obs_track/scenario/scenario_limits.hpp"

namespace obs_track::io {

// Which finite numbers a field takes (scenario/key_range.hpp: an interval with its reason).
// NaN and infinities are never accepted.
using Range = KeyRange;

// A numeric key as the schema declares it: its dotted path and the closed or open interval it
// takes (for the property test of every numeric key, tests/io/test_numeric_keys.cpp).
struct NumericKey {
  std::string path;    // "noise.range_std"; a list's items are "ekf.process_std[0]"
  bool integer = false;
  double min = 0, max = 0;
  bool min_open = false, max_open = false;  // (0, max] for Range::positive, [0, 1) for a threshold
  std::string min_text, max_text;  // an integer key's bounds exactly (a double cannot hold 2^64 - 1)
};

class MapReader {
 public:
  // Reads `map`, known as `path` ("" for the top level). A null node reads as an empty map, so
  // a section whose keys are all commented out is valid. `mark` locates problems with the map
  // as a whole, such as a required key that is missing.
  MapReader(Diagnostics& diagnostics, const YAML::Node& map, std::string path, YAML::Mark mark);

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;

  // Each call below declares `key` valid in this map. The readers set `out` only when the key
  // is present and its value valid: an absent key keeps the default already in `out`, and a
  // bad value is reported and leaves `out` alone.
  bool has(std::string_view key);
  void real(std::string_view key, double& out, Range range = Range::any);
  void reals(std::string_view key, std::span<double> out, Range range = Range::any);
  template <class Int>  // int, long or std::uint64_t; from min to max inclusive
  void integer(std::string_view key, Int& out, Int min, Int max = std::numeric_limits<Int>::max());
  void boolean(std::string_view key, bool& out);  // YAML 1.2's true or false (yaml_numbers.hpp)
  void text(std::string_view key, std::string& out);
  // A list of at least `min_count` points [x, y] (a list of lists of two numbers).
  void points(std::string_view key, std::vector<std::array<double, 2>>& out, std::size_t min_count);
  // An enum spelled as one of `allowed`'s to_string names. False when the value is present
  // but not one of them (so the caller can skip keys that depend on it).
  template <class Enum, std::size_t N>
  bool choice(std::string_view key, Enum& out, const std::array<Enum, N>& allowed);
  // A nested map (absent reads as empty); nullopt, after reporting, when it is not a map.
  std::optional<MapReader> section(std::string_view key);
  // The same without declaring or reporting anything: for the checks that run after reading,
  // which locate their problems in a section already read. nullopt when it is not a map.
  std::optional<MapReader> lookup(std::string_view key) const;

  // "KEY.PATH: expected EXPECTATION, got VALUE" for a present key failing a check that spans
  // several fields (duration a multiple of dt, say).
  void report_expected(std::string_view key, std::string_view expectation);
  // "MESSAGE", located at `key`'s value, or at this map when `key` is absent.
  void report(std::string_view key, std::string_view message);
  // Whether `key`'s value was already refused (a problem reported at it).
  bool refused(std::string_view key) const;

  // Whether the limits of scenario_limits.hpp apply here or --force lifted them. A section
  // inherits its parent's policy.
  void set_limit_policy(LimitPolicy policy) { limit_policy_ = policy; }
  bool limits_enforced() const { return limit_policy_ == LimitPolicy::enforce; }

  // Takes every key as valid: for a map whose valid keys cannot be known (its type is bad).
  void accept_all_keys() { accept_all_ = true; }

  // Every numeric key read from here on (in sections too) is also listed in `out`.
  void record_numeric_keys(std::vector<NumericKey>* out) { numeric_keys_ = out; }

  // The keys declared valid so far, in the order the schema asked for them.
  const std::vector<std::string>& known_keys() const { return known_; }

  // The keys valid in this map under one value of a setting made elsewhere.
  struct KeysUnder {
    std::string setting;  // "vehicle.type unicycle"
    std::vector<std::string> keys;
  };
  // For a map whose valid keys depend on a setting made elsewhere: an unknown key is reported
  // as "unknown key 'noise.heading_std' for vehicle.type glider", and one valid under another
  // value of that setting (`others`) says so.
  void keys_depend_on(std::string setting, std::vector<KeysUnder> others);

  // Reports duplicate keys, keys that are not plain text, and keys never declared valid.
  void finish();

 private:
  struct Entry {
    std::string key;  // empty when the key is not a scalar
    YAML::Node key_node;
    YAML::Node value;
  };

  const Entry* find(std::string_view key);
  YAML::Mark mark_of(const Entry& entry) const;
  bool choose(std::string_view key, const std::vector<std::string>& names, std::size_t& index);
  void fail(const std::string& path, const YAML::Mark& mark, std::string_view expectation,
            const YAML::Node& got);
  std::optional<double> check_real(const YAML::Node& node, const std::string& path,
                                   const YAML::Mark& mark, Range range);
  void report_key_problems(std::size_t index);
  std::string unknown_key_message(const std::string& path, const std::string& key) const;

  Diagnostics* diagnostics_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;  // in the order the schema asked, for the list of valid keys
  bool accept_all_ = false;
  LimitPolicy limit_policy_ = LimitPolicy::enforce;
  std::string setting_;  // what the valid keys depend on, if anything
  std::vector<KeysUnder> others_;
  std::vector<NumericKey>* numeric_keys_ = nullptr;
  void note_real(const std::string& path, Range range);
};

template <class Enum, std::size_t N>
bool MapReader::choice(std::string_view key, Enum& out, const std::array<Enum, N>& allowed) {
  std::vector<std::string> names;
  for (Enum value : allowed) names.emplace_back(to_string(value));
  std::size_t index = N;
  if (!choose(key, names, index)) return false;
  if (index < N) out = allowed[index];
  return true;
}

}  // namespace obs_track::io
