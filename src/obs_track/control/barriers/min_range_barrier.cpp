#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier_part.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/motion_condition.hpp"
#include "obs_track/math/observability.hpp"

namespace obs_track {

double safety_reach(double distance, double buffer, double estimate_sigmas, const Eigen::MatrixXd& covariance) {
  double reach = distance + buffer;
  if (estimate_sigmas > 0.0 && covariance.rows() >= 2) {
    const double lambda_max = largest_eigenvalue_2x2(covariance.topLeftCorner<2, 2>());
    reach += estimate_sigmas * std::sqrt(std::max(0.0, lambda_max));
  }
  return reach;
}

BarrierCondition MinRangeBarrier::condition(const BarrierContext& ctx) const {
  const RelativeMotion& m = ctx.motion;
  const double reach = safety_reach(distance_, buffer_, estimate_sigmas_, ctx.feedback.covariance);
  const double r2 = m.position.squaredNorm();
  const double h_dot = 2.0 * m.position.dot(m.velocity);
  // h'' + 2 lambda h' + lambda^2 h_b at u = 0 but for a_r's part, 2 p_r . a_r(u).
  const double drift = 2.0 * m.velocity.squaredNorm() + 2.0 * rate_ * h_dot + rate_ * rate_ * (r2 - reach * reach);
  VelocityTerms velocity;
  velocity.linear = 4.0 * rate_ * m.position;  // 2 lambda h' = 4 lambda p_r . v_r(u)
  velocity.squared = 2.0;                      // 2 ||v_r(u)||^2
  return motion_condition(m, r2 - distance_ * distance_, drift, 2.0 * m.position, velocity);
}

std::unique_ptr<Barrier> MinRangeBarrierPart::build(const Params& p, const BarrierBuildContext&) {
  return std::make_unique<MinRangeBarrier>(p.distance, p.buffer, p.rate, softness_of(p), p.estimate_sigmas);
}

}  // namespace obs_track
