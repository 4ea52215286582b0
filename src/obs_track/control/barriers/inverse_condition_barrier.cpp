#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_part.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/motion_condition.hpp"
#include "obs_track/math/observability.hpp"

namespace obs_track {

BarrierCondition InverseConditionBarrier::condition(const BarrierContext& ctx) const {
  const RelativeMotion& m = ctx.motion;
  require_input_free_horizontal_velocity(m, name());
  const Eigen::Vector2d p = m.position.head<2>(), vr = m.velocity.head<2>();
  const double D = p.x() * vr.y() - p.y() * vr.x();
  const double F = p.squaredNorm() + vr.squaredNorm();
  const double c = F > 0.0 ? inverse_condition_number_2x2(p.x(), p.y(), vr.x(), vr.y()) : 0.0;
  const double value = c - threshold_;
  if (F <= 0.0) return motion_condition(m, value, gamma_ * value, Eigen::Vector3d::Zero());
  // dc/dt = k (sign(D) D' F - |D| F'), k = (dc/dg) / F^2 (header); the part of D' and F' in a_r
  // is (-y_r, x_r) . a_r and 2 v_r . a_r, the rest is 2 p_r . v_r in F'.
  const double sign = D >= 0.0 ? 1.0 : -1.0;
  const double q = std::abs(D);
  const double c2 = c * c;
  const double k = (1.0 + c2) * (1.0 + c2) / std::max(1.0 - c2, 1e-6) / (F * F);
  const Eigen::Vector2d w = k * (sign * F * Eigen::Vector2d(-p.y(), p.x()) - 2.0 * q * vr);
  const double drift = -k * q * 2.0 * p.dot(vr) + gamma_ * value;
  return motion_condition(m, value, drift, Eigen::Vector3d(w.x(), w.y(), 0.0));
}

std::unique_ptr<Barrier> InverseConditionBarrierPart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<InverseConditionBarrier>(c.gamma, p.threshold, softness_of(p));
}

}  // namespace obs_track
