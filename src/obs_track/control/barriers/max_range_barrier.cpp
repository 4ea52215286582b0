#include "obs_track/control/barriers/max_range_barrier.hpp"
#include "obs_track/control/barriers/max_range_barrier_part.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/barriers/motion_condition.hpp"

namespace obs_track {

BarrierCondition MaxRangeBarrier::condition(const BarrierContext& ctx) const {
  const RelativeMotion& m = ctx.motion;
  // safety_reach widens a lower bound by the buffer and the sigmas; the same margin narrows this one.
  const double margin = safety_reach(0.0, buffer_, estimate_sigmas_, ctx.feedback.covariance);
  const double reach = std::max(0.0, distance_ - margin);
  const double r2 = m.position.squaredNorm();
  const double h_dot = -2.0 * m.position.dot(m.velocity);
  // h'' + 2 lambda h' + lambda^2 h_b at u = 0 but for a_r's part, -2 p_r . a_r(u).
  const double drift = -2.0 * m.velocity.squaredNorm() + 2.0 * rate_ * h_dot + rate_ * rate_ * (reach * reach - r2);
  VelocityTerms velocity;
  velocity.linear = -4.0 * rate_ * m.position;  // 2 lambda h' = -4 lambda p_r . v_r(u)
  velocity.squared = -2.0;                      // -2 ||v_r(u)||^2
  return motion_condition(m, distance_ * distance_ - r2, drift, -2.0 * m.position, velocity);
}

std::unique_ptr<Barrier> MaxRangeBarrierPart::build(const Params& p, const BarrierBuildContext&) {
  return std::make_unique<MaxRangeBarrier>(p.distance, p.buffer, p.rate, softness_of(p), p.estimate_sigmas);
}

}  // namespace obs_track
