#pragma once
// The unicycle's backup model (vehicles/backup_model.hpp): state [x_r, y_r, 0, psi, v], input
// [u1, u2], the plant's equations (paper Eq. 18) without the speed bound (the backup laws only
// brake). Laws:
// - brake: u1 = -clamp(v / step, -a_max, a_max), u2 = 0: the deceleration limit until the
//   speed reaches 0 (exactly, within one rollout step), then at rest, an equilibrium;
// - turn_away: the same u1, and u2 at the turn-rate limit turning the velocity away from the
//   target's bearing, u2 = -r_max sat(((v e_psi) x q) / (0.25 v_max)), q the unit vector to the
//   target: it bends the braking path off the line of sight while the speed lasts;
// - match: take up the target's velocity (match_input below), relative rest.

#include <memory>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/vehicles/backup_model.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

std::unique_ptr<BackupModel> unicycle_backup_model(const UnicycleParams& params, const Feedback& feedback, BackupLaw law);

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
