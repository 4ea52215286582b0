#pragma once
// The ROV's backup model (vehicles/backup_model.hpp): state [x_r, y_r, z_r, psi, u, v, w, r]
// (z_r the depth minus the target's), input [u_cmd, v_cmd, w_cmd, r_cmd], the plant's equations
// (vehicles/rov/rov.hpp), affine in every input. Each velocity is stopped by the command that
// brings it exactly to 0 at the end of one rollout step, clamped to the box,
//   stop(x) = clamp(-x e / (1 - e), -x_max, x_max),  e = exp(-step / T),
// i.e. full reverse until the last step, which lands on rest. Laws:
// - brake: every velocity stopped: at rest within (T ln 2 + step) per axis, an equilibrium;
// - turn_away: the holonomic ROV does not need to turn to leave: its horizontal command points
//   away from the target in the body frame, (surge_max sat(b_x / 0.25 m), sway_max sat(b_y / 0.25 m)),
//   b = R(psi)^T (x_r, y_r); the heave away from the target's depth, heave_max sat(z_r / 0.25 m),
//   kept from lifting the ROV above the surface (rov_surface_bound); the yaw rate stopped;
// - match: the horizontal command is the target's velocity in the body frame, clamped to the
//   box (relative rest where the box allows it); heave and yaw rate stopped.

#include <memory>

#include "obs_track/vehicles/backup_model.hpp"
#include "obs_track/vehicles/rov/rov_params.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

std::unique_ptr<BackupModel> rov_backup_model(const RovParams& params, const Feedback& feedback, BackupLaw law);

// The command that stops a velocity x with time constant T exactly after `step`, within +-x_max.
double rov_stop_command(double x, double x_max, double time_constant, double step);

}  // namespace obs_track
