#pragma once
// The AUV's backup model (vehicles/backup_model.hpp): state [x_r, y_r, z_r, psi, v] (z_r the
// depth minus the target's), input [a, r, w], the plant's equations without the speed bound.
// Laws, as the unicycle's in the horizontal (vehicles/unicycle_backup_laws.hpp):
// - brake: a = -clamp(v / step, -a_max, a_max), r = 0, w = 0 (hold the depth): at rest, an
//   equilibrium;
// - turn_away: the same surge, r turning away at the limit, and the heave away from the
//   target's depth, w = w_max sat(z_r / 0.25 m), kept from lifting the AUV above the surface
//   (w >= -z / step);
// - match: the unicycle's match law in the horizontal (take up the target's velocity), the
//   depth held: relative rest.

#include <memory>

#include "obs_track/vehicles/auv/auv_params.hpp"
#include "obs_track/vehicles/backup_model.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

std::unique_ptr<BackupModel> auv_backup_model(const AuvParams& params, const Feedback& feedback, BackupLaw law);

}  // namespace obs_track
