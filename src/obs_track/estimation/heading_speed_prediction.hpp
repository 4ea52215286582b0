#pragma once
// The prediction shared by the EKFs on [x_r, y_r, psi, v] (docs/model/estimation.md).

#include "obs_track/estimation/estimator.hpp"

namespace obs_track {

// The prediction of an EKF on [x_r, y_r, psi, v] (this one and the AUV's, whose heave rate does
// not move that state): the exact unicycle step with the surge acceleration and the turn rate,
// its Jacobian by AutoDiff, and the target's known displacement from `now` to `next`.
void predict_heading_speed_belief(Belief& belief, double accel, double turn_rate, double dt, double speed_max,
                                  const Eigen::MatrixXd& Q, const TargetState& now, const TargetState& next);

}  // namespace obs_track
