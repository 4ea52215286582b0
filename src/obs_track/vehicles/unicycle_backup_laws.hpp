#pragma once
// The backup laws of a heading-and-speed horizontal motion (vehicles/unicycle_kinematics.hpp),
// shared by the unicycle's and the AUV's backup models (vehicles/backup_model.hpp).

#include <Eigen/Core>

namespace obs_track {

// The turn-away rate of a unicycle-like horizontal motion (shared with the AUV): at the limit
// r_max, turning the velocity v (cos psi, sin psi) away from the target's bearing.
double turn_away_rate(double psi, double v, const Eigen::Vector3d& relative, double turn_rate_max, double speed_max);

// The match law of a unicycle-like horizontal motion (shared with the AUV): [u1, u2] that take
// the velocity to the target's v_t, the heading turned at up to the limit onto v_t's line
// (forward or reversing, whichever is nearer: u2 = clamp(2 sin(2 e), +-r_max), e the angle from
// the heading to v_t), the speed to v_t's component along the heading (u1 =
// clamp((v_t . e_psi - v) / step, +-a_max)). At relative rest with a target at constant
// velocity (|v_t| <= speed_max) it stays there: an invariant set.
Eigen::Vector2d match_input(double psi, double v, const Eigen::Vector3d& target_velocity, double accel_max,
                            double turn_rate_max, double step);

}  // namespace obs_track
