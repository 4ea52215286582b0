#pragma once
// The glider's backup model (vehicles/backup_model.hpp): the 18-number state of glider_model.hpp
// with the position relative to the target (z the depth minus the target's), input
// [m0, r_p1, delta], glider_derivative itself (affine in m0 and r_p1, quadratic in the tail
// through its drag). The actuators are taken to follow their commands at once (with slew limits
// on, the rollout is the model without them: the feedback has no actuator positions).
// Laws (the glider has no brake and no rest state; it sheds speed only by reversing buoyancy):
// - brake: the braking runs' input (vehicles/glider/glider_braking.hpp), buoyancy and moving mass at
//   their limits against the current vertical velocity, m0 = -m0_max sat(v_z / 0.02 m/s),
//   r_p1 = r_p1_max m0 / m0_max, tail 0;
// - turn_away: buoyancy and moving mass at their limits away from the target's depth,
//   m0 = m0_max sat(z_r / 0.25 m) (below the target: sink further; above: rise), r_p1 as above,
//   and the tail at its limit turning the horizontal velocity away from the target's bearing,
//   delta = -delta_max sat(((v_h x q) / |v_h|) / 0.25) (delta > 0 turns the heading
//   counter-clockwise in x-y, psi' ~ G V_h delta with G > 0);
// - match: buoyancy as turn_away, the tail at up to its limit turning the horizontal velocity
//   onto the target's course, delta = delta_max sat(((v_h x v_t) / (|v_h| |v_t|)) / 0.25) (the
//   glider cannot take up the target's speed: it follows its course).

#include <memory>

#include "obs_track/vehicles/glider/glider_params.hpp"
#include "obs_track/vehicles/backup_model.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

std::unique_ptr<BackupModel> glider_backup_model(const GliderParams& params, const Feedback& feedback, BackupLaw law);

}  // namespace obs_track
