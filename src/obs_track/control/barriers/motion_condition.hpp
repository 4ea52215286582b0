#pragma once
// The one place where a barrier's derivative, written against the relative motion, becomes a
// BarrierCondition in the input.
//
// Every barrier here is a function of the relative position and velocity (and the estimator's
// covariance), so its highest derivative that contains the input has the form
//
//   drift + w_a . a_r(u) + w_v . (v_r(u) - v_r(0)) + q (||v_r(u)||^2 - ||v_r(0)||^2),
//
// with everything at u = 0 already in drift. With the motion's exact input dependence
// (vehicles/relative_motion.hpp: v_r(u) = v + V u, a_r(u) = a + G u + [u^T C_i u / 2]_i) this is
//
//   gain      = G^T w_a + V^T (w_v + 2 q v),
//   curvature = sum_i w_a,i C_i + 2 q V^T V,
//   drift    += w_a . a,
//
// exactly (no linearisation). The curvature stays empty when the motion has none (the condition
// is then affine and the filter solves it as an exact QP).

#include <Eigen/Core>

#include "obs_track/control/barrier.hpp"
#include "obs_track/vehicles/relative_motion.hpp"

namespace obs_track {

struct VelocityTerms {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();  // w_v
  double squared = 0.0;                              // q
};

BarrierCondition motion_condition(const RelativeMotion& motion, double value, double drift,
                                  const Eigen::Vector3d& acceleration_weight, const VelocityTerms& velocity = {});

// A barrier written on the horizontal O_p (det_op, inverse_condition) needs a horizontal
// relative velocity that the held input does not move; it throws a clear error otherwise.
void require_input_free_horizontal_velocity(const RelativeMotion& motion, const char* barrier);

}  // namespace obs_track
