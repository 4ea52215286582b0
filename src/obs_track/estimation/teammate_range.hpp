#pragma once
// A range to a teammate, for an estimator of the tracker's own position (the paper's problem in
// a team, docs/model/teams.md, "Ranges between trackers"). The teammate's position is known only
// by its own estimate, which arrives with the range: both positions are relative to the one
// communicated target, so their difference estimates the trackers' offset whatever the target
// does, and the vertical offset is the difference of the two measured depths.

#include <Eigen/Core>

#include "obs_track/estimation/teammate_range_params.hpp"

namespace obs_track {

struct TeammateRange {
  double range = 0.0;     // m, measured (slant)
  double variance = 0.0;  // m^2, of the range's noise
  Eigen::Vector2d teammate_relative = Eigen::Vector2d::Zero();        // its estimate, relative to the target
  Eigen::Matrix2d teammate_covariance = Eigen::Matrix2d::Zero();      // and that estimate's covariance
  double depth_offset = 0.0;  // m, own depth minus the teammate's
  TeammateRangeRule rule = TeammateRangeRule::independent;
};

}  // namespace obs_track
