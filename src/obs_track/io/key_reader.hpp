#pragma once
// Reads keys that parts declare once (scenario/scenario_keys.hpp lists the declarations) from a
// MapReader: each declaration becomes the MapReader call of its type, with its range; a section
// becomes a nested MapReader, finished (its unknown keys reported) once its keys are read. The
// unit and meaning are for the writer and the reference; reading ignores them.

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "obs_track/io/map_reader.hpp"

namespace obs_track::io {

// What each section's valid keys depend on, set by the caller (the vehicle type): applied to
// every section the reader opens, so that an unknown key says which vehicle it was judged for.
class SectionDependence {
 public:
  virtual ~SectionDependence() = default;
  virtual void apply(MapReader& section) const = 0;
};

struct KeyReader {
  MapReader& map;
  const SectionDependence* dependence = nullptr;
  const char* read_already = "";  // a top-level key the caller read itself first (schema_version)

  void real(const char* key, double& v, KeyRange range, const char*, const char*) { map.real(key, v, range); }
  template <std::size_t N>
  void reals(const char* key, std::array<double, N>& v, KeyRange range, const char*, const char*) {
    map.reals(key, std::span<double>(v), range);
  }
  void optional_real(const char* key, std::optional<double>& v, KeyRange range, const char*, const char*) {
    double read = std::numeric_limits<double>::quiet_NaN();  // stays NaN unless a valid value is read
    map.real(key, read, range);
    if (!std::isnan(read)) v = read;
  }
  template <class Int>
  void integer(const char* key, Int& v, Int min, Int max, const char*, const char*) {
    if (std::string_view(key) == read_already) return;
    map.integer(key, v, min, max);
  }
  void boolean(const char* key, bool& v, const char*) { map.boolean(key, v); }
  void text(const char* key, std::string& v, const char*) { map.text(key, v); }
  void points(const char* key, std::vector<std::array<double, 2>>& v, std::size_t min_count, const char*,
              const char*) {
    map.points(key, v, min_count);
  }
  template <class Enum, std::size_t N>
  void choice(const char* key, Enum& v, const std::array<Enum, N>& allowed, const char*) {
    map.choice(key, v, allowed);
  }
  // The keys beside an unknown value cannot be judged: they are all accepted.
  template <class Enum, std::size_t N, class F>
  void variant(const char* key, Enum& v, const std::array<Enum, N>& allowed, const char*, F&& declare) {
    if (!map.choice(key, v, allowed)) return map.accept_all_keys();
    declare(*this);
  }
  template <class F>
  void section(const char* key, const char*, F&& declare) {
    std::optional<MapReader> child = map.section(key);
    if (!child) return;  // not a map: reported
    if (dependence) dependence->apply(*child);
    KeyReader keys{*child, dependence};
    declare(keys);
    child->finish();
  }
};

}  // namespace obs_track::io
