#pragma once
// The checks that span several keys, run after every key is read (io/scenario_schema.cpp):
// one problem per key, so a check says nothing of a key whose value the reader already refused
// (it would only judge the default left in its place). Each names the section and key it
// blames, so that the problem is located at that key's value in the file, or at its section
// when the file leaves the key out ("got the default"). The
// vehicles' parts (vehicles/*_part.hpp) write their own checks against this interface, without
// seeing YAML.

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "obs_track/io/map_reader.hpp"

namespace obs_track::io {

class CrossKeyChecks {
 public:
  explicit CrossKeyChecks(MapReader& root) : root_(root) {}

  // "0.3", as the messages print numbers.
  static std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
  }

  // The section at the dotted `section` path, quietly; nullopt when it (or a parent) is not a map
  // (already reported by the reader).
  std::optional<MapReader> section(std::string_view path) const {
    std::optional<MapReader> map;
    for (std::size_t start = 0;;) {
      const std::size_t dot = path.find('.', start);
      const std::string_view part = path.substr(start, dot == std::string_view::npos ? dot : dot - start);
      map = map ? map->lookup(part) : root_.lookup(part);
      if (!map || dot == std::string_view::npos) return map;
      start = dot + 1;
    }
  }
  bool readable(std::string_view name) const { return section(name).has_value(); }
  bool has(std::string_view name, std::string_view key) const {
    std::optional<MapReader> map = section(name);
    return map && map->has(key);
  }
  std::string path_of(std::string_view name, std::string_view key) const { return std::string(name) + "." + std::string(key); }

  // Unless `ok`, reports `key`, whose value is `value`, as "PATH: expected EXPECTATION, got
  // 'TEXT'", or "got the default VALUE" when the file leaves it out (and a limit given elsewhere
  // excludes its default).
  void expect(std::string_view name, std::string_view key, double value, bool ok, const std::string& expectation) const {
    if (ok) return;
    std::optional<MapReader> map = section(name);
    if (!map || map->refused(key)) return;
    if (map->has(key)) return map->report_expected(key, expectation);
    map->report(key, map->path_of(key) + ": expected " + expectation + ", got the default " + number(value));
  }
  // "MESSAGE" located at `key` of `name` (or at the section when the key is absent).
  void report(std::string_view name, std::string_view key, std::string_view message) const {
    if (std::optional<MapReader> map = section(name); map && !map->refused(key)) map->report(key, message);
  }

  // "a speed within +-vehicle.speed_max = 0.3".
  static std::string within_limit(std::string_view what, std::string_view limit_key, double limit) {
    return std::string(what) + " within +-vehicle." + std::string(limit_key) + " = " + number(limit);
  }

  // An EKF measurement std left out assumes the true noise level `truth` of noise.`noise_key`
  // (`source` says so in the message). A true level of 0 is a fine simulation choice, but a zero
  // measurement std would make the EKF's R singular, so then the user must choose the EKF's value.
  void default_from_noise(std::string_view noise_key, double truth, double& measurement_std, std::string_view ekf_key,
                          std::string_view source) const {
    measurement_std = truth;
    if (truth != 0.0) return;
    report("noise", noise_key,
           "ekf." + std::string(ekf_key) + ": must be given when noise." + std::string(noise_key) + " is 0 (it defaults to " +
               std::string(source) + ", and a zero std makes the EKF's R singular)");
  }

  MapReader& root() const { return root_; }

 private:
  MapReader& root_;
};

}  // namespace obs_track::io
