#pragma once
// The glider's motion relative to its target at a sample (vehicles/relative_motion.hpp), with
// the relative acceleration as an exact function of the inputs u = [m0, r_p1, delta].
//
// a_r = R (w x v + v') - a_ta is the inertial relative acceleration (docs/model/glider.md,
// "Barrier", extended to 3D: the target swims at a constant depth). The body acceleration v' is
// linear in the buoyancy m0, quadratic in the tail angle delta (drag ~ delta^2) and free of the
// movable mass r_p1 (a moment only; docs/model/glider.md, "Input-affine structure"), so exactly
//   a_r(u) = base + m0 per_m0 + delta per_delta + delta^2 per_delta2,
// determined by v' at three tail angles and one buoyancy: acceleration_gain has the columns
// (per_m0, 0, per_delta) and acceleration_curvature[i] is 2 per_delta2[i] at (delta, delta).
// The velocity R v does not depend on u within the sample (velocity_gain empty).

#include "obs_track/vehicles/glider/glider_params.hpp"
#include "obs_track/vehicles/relative_motion.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

// At a glider feedback state (vehicles/glider/glider.hpp layout: the filter's horizontal position, the
// measured depth, attitude and body velocity and rate) and the target's motion.
RelativeMotion glider_relative_motion(const GliderParams& model, const Feedback& feedback);

// The quasi-steady turn model (Vehicle::steady_turn_motion): the horizontal acceleration is
// that of the turn the tail sets up, a_h = V_h psi' n with psi' = G V_h delta (G = turn_gain,
// the course law's, 1/m; n the unit normal to the horizontal velocity v_h), the speed's change
// neglected, less the target's acceleration; the vertical is left at 0. Affine in delta and
// free of m0 and r_p1: it makes det_op act through the turn it commands, as the unicycle's does
// through its turn rate. A model, not the plant's derivative: no invariance guarantee.
RelativeMotion glider_steady_turn_motion(const Feedback& feedback, double turn_gain);

}  // namespace obs_track
