#pragma once
// The rule of a range to a teammate (estimation/teammate_range_update.hpp), a plain value the
// team's settings name (team.tracker_ranges.update, sim/team_params.hpp).

#include <array>

namespace obs_track {

// How the update treats the teammate's estimate: as independent of the tracker's own (the plain
// EKF update, overconfident once the two have ranged each other), or by split covariance
// intersection (consistent whatever the two estimates share; it gains only where the teammate
// knows its position better than the tracker knows its own).
enum class TeammateRangeRule { independent, split_covariance_intersection };
inline constexpr std::array kTeammateRangeRules{TeammateRangeRule::independent,
                                                TeammateRangeRule::split_covariance_intersection};
constexpr const char* to_string(TeammateRangeRule r) {
  return r == TeammateRangeRule::independent ? "independent" : "split_covariance_intersection";
}

}  // namespace obs_track
