#pragma once
// The update of an estimator of the tracker's own position with a range to a teammate
// (estimation/teammate_range.hpp). The state starts with the relative position x (the contract of
// every estimator, estimation/estimator.hpp); with the teammate's estimate x_j, covariance P_j and
// the depth offset dz:
//   rho = sqrt(||x - x_j||^2 + dz^2),   H = [(x - x_j)^T / rho, 0, ..., 0],
//   R = sigma^2 + g^T P_j g,   g = (x - x_j) / rho (H's first two entries),
// the teammate's uncertainty along the line of sight added to the range's noise.
//
// independent: the EKF update as written, the teammate's error taken as independent of the
// tracker's own. After the first exchanges it is not (each has used the other's estimate), so the
// update is overconfident: the position NEES of a team with ranges measures by how much.
// split_covariance_intersection (Julier and Uhlmann's split CI, the range's noise the independent
// part, both estimates the possibly correlated part): prior P / w, R = sigma^2 + g^T P_j g / (1 - w),
// w in (0, 1] minimising the determinant of the posterior covariance,
//   det P+ = w^(1 - n) det P R / (a + R w),   a = g^T P g over the whole state (n entries);
// consistent whatever the two estimates share; w = 1 (with P_j != 0) leaves the belief alone.

#include "obs_track/estimation/kalman.hpp"
#include "obs_track/estimation/teammate_range.hpp"

namespace obs_track {

UpdateReport teammate_range_update(Belief& belief, const TeammateRange& range);

}  // namespace obs_track
