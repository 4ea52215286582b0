#pragma once
// Shared helpers for the tests: a seeded generator for random test points, bundled paths.

#include <random>
#include <string>

namespace obs_track::test {

inline std::string source_path(const std::string& relative) { return std::string(OBS_TRACK_SOURCE_DIR) + "/" + relative; }

// Uniform draws for random test points (not the simulator's noise).
class RandomPoints {
 public:
  explicit RandomPoints(unsigned seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace obs_track::test
