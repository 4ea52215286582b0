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

#include "obs_track/vehicles/unicycle/unicycle_params.hpp"
#include "obs_track/vehicles/backup_model.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

std::unique_ptr<BackupModel> unicycle_backup_model(const UnicycleParams& params, const Feedback& feedback, BackupLaw law);

}  // namespace obs_track
