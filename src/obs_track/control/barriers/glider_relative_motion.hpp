#pragma once
// The glider's motion relative to its target at a sample, with the relative acceleration as an
// exact function of the inputs: the common ground of the glider's barriers.
//
// Every barrier of the glider is a function of the relative position and velocity (and, for
// `covariance`, of the EKF's covariance), so its highest derivative that contains the input is
// drift + w . a_r(u), with a_r = R (w x v + v') - a_ta the inertial relative acceleration
// (docs/model/glider.md, "Barrier", extended to 3D: the target swims at a constant depth). The
// body acceleration v' is linear in the buoyancy m0, quadratic in the tail angle delta (drag ~
// delta^2) and free of the movable mass r_p1 (a moment only; docs/model/glider.md,
// "Input-affine structure"), so exactly
//   a_r(u) = base + m0 per_m0 + delta per_delta + delta^2 per_delta2,
// determined by v' at three tail angles and one buoyancy. Any condition drift + w . a_r(u) is
// then a BarrierCondition in u = [m0, r_p1, delta] with gain (w.per_m0, 0, w.per_delta) and
// curvature 2 w.per_delta2 on delta: the shape the glider's CBF filter solves.

#include <Eigen/Core>

#include "obs_track/control/barrier.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct GliderRelativeMotion {
  Eigen::Vector3d position;  // x_r, y_r (horizontal, tracker minus target), depth - target depth
  Eigen::Vector3d velocity;  // R v - (v_ta, 0)
  Eigen::Vector3d base, per_m0, per_delta, per_delta2;  // a_r(u), inertial, m/s^2

  Eigen::Vector3d acceleration(double m0, double delta) const {
    return base + m0 * per_m0 + delta * per_delta + (delta * delta) * per_delta2;
  }
};

// At a glider feedback state (vehicles/glider.hpp layout: the filter's horizontal position, the
// measured depth, attitude and body velocity and rate) and the target's motion.
GliderRelativeMotion glider_relative_motion(const GliderParams& model, const Feedback& feedback);

// The condition drift + weight . a_r(u) >= 0 as a BarrierCondition with the given value h.
BarrierCondition glider_condition(const GliderRelativeMotion& motion, double value, double drift,
                                  const Eigen::Vector3d& weight);

}  // namespace obs_track
