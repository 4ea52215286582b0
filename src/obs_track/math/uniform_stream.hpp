#pragma once
// Seeded uniform draws in [0, 1) that are the same on every standard library: the 53 high bits of
// std::mt19937_64 (fully specified by the standard), not std::uniform_real_distribution (whose
// algorithm is the library's).

#include <cstdint>
#include <random>

namespace obs_track {

class UniformStream {
 public:
  explicit UniformStream(std::uint64_t seed) : engine_(seed) {}
  double next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace obs_track
