#pragma once
// Wall-clock seconds since a point, for the loop's per-part timings (sim/run_record.hpp,
// LoopTimings): a steady clock, never the system's.

#include <chrono>

namespace obs_track {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace obs_track
