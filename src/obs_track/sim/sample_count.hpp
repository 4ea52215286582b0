#pragma once
// A duration in whole samples, rounded to the nearest: the links count samples, never
// accumulated times (sim/range_link.hpp, sim/team_link.hpp).

#include <cmath>

namespace obs_track {

inline long samples_of(double seconds, double dt) { return static_cast<long>(std::floor(seconds / dt + 0.5)); }

}  // namespace obs_track
