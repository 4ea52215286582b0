#pragma once
// Fusing Gaussian estimates of one state held by several trackers (docs/model/teams.md,
// "Fusion"), free of any model.
//
// average: the reference setup's distributed EKF, the mean of the estimates' information,
//   Omega = (1/n) sum Omega_i, z = (1/n) sum Omega_i x_i, x = Omega^-1 z. When the estimates
//   share information (a range heard by both, their common prior) the average counts it as if
//   it were independent: the fused covariance can be smaller than the error it describes.
// covariance intersection: Omega = w Omega_a + (1 - w) Omega_b, z likewise, with w in [0, 1]
//   minimising det(Omega^-1): consistent whatever the two share (Julier and Uhlmann). More than
//   two estimates are intersected in turn.

#include <vector>

#include "obs_track/estimation/kalman.hpp"

namespace obs_track {

Belief average_information(const std::vector<const Belief*>& estimates);
Belief covariance_intersection(const std::vector<const Belief*>& estimates);

// The weight w of covariance_intersection(a, b) (tests).
double covariance_intersection_weight(const Belief& a, const Belief& b);

}  // namespace obs_track
