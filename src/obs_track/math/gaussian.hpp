#pragma once
// Seeded Gaussian draws that are the same on every standard library.
// std::normal_distribution is implementation-defined (libstdc++ and libc++ give different
// sequences), so we draw uniforms from std::mt19937_64 (fully specified by the standard) and
// apply our own Box-Muller transform.

#include <cstdint>
#include <random>

namespace obs_track {

// SplitMix64 finaliser: derives independent stream seeds from (scenario seed, purpose),
// so adding a new random stream never shifts the draws of an existing one.
std::uint64_t derive_stream_seed(std::uint64_t seed, std::uint64_t purpose);

class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed) : engine_(seed) {}

  // Standard normal draw. Box-Muller yields pairs; the second value is kept for the next
  // call, so the sequence depends only on the number of draws made.
  double next();

 private:
  double uniform_open();  // in (0, 1): never 0, so log() is finite

  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace obs_track
