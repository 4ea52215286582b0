#pragma once
// Reads keys that a part declares once (a `declare_keys(keys, params)` function beside its
// parameter struct) from a MapReader: each declaration becomes the MapReader call of its type,
// with its range. The unit and meaning are for the writer and the reference; reading ignores
// them.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "obs_track/io/map_reader.hpp"

namespace obs_track::io {

struct KeyReader {
  MapReader& map;

  void real(const char* key, double& v, KeyRange range, const char*, const char*) { map.real(key, v, range); }
  template <std::size_t N>
  void reals(const char* key, std::array<double, N>& v, KeyRange range, const char*, const char*) {
    map.reals(key, std::span<double>(v), range);
  }
  void boolean(const char* key, bool& v, const char*) { map.boolean(key, v); }
  void text(const char* key, std::string& v, const char*) { map.text(key, v); }
  void points(const char* key, std::vector<std::array<double, 2>>& v, std::size_t min_count, const char*,
              const char*) {
    map.points(key, v, min_count);
  }
};

}  // namespace obs_track::io
