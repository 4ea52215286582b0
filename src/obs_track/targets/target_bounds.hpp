#pragma once
// The ranges the target paths' keys share: a target within a thousand kilometres of the origin,
// moving at most at 100 m/s, no deeper than the deepest ocean, with a period at most as long
// as the longest run (simulation.duration's bound).

#include "obs_track/scenario/key_range.hpp"

namespace obs_track::target_bounds {

inline constexpr KeyRange kPlace = KeyRange::within(1e6, "m: a thousand kilometres from the origin");
inline constexpr KeyRange kSize = KeyRange::non_negative.at_most(1e5, "m: a hundred kilometres");
inline constexpr KeyRange kRadius = KeyRange::positive.at_most(1e5, "m: a hundred kilometres");
inline constexpr KeyRange kPeriod = KeyRange::positive.at_most(1e7, "s: as simulation.duration");
inline constexpr KeyRange kSpeed = KeyRange::positive.at_most(100.0, "m/s: far beyond any swimmer");
inline constexpr KeyRange kVelocity = KeyRange::within(100.0, "m/s: far beyond any swimmer");
inline constexpr KeyRange kAngle = KeyRange::within(1e3, "rad: 160 turns; a larger angle only loses digits in sin and cos");
inline constexpr KeyRange kDepth = KeyRange::non_negative.at_most(1.1e4, "m: deeper than the deepest ocean");

}  // namespace obs_track::target_bounds
