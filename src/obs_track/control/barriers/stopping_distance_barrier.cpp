#include "obs_track/control/barriers/stopping_distance_barrier.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier_part.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/barriers/motion_condition.hpp"

namespace obs_track {

BarrierCondition StoppingDistanceBarrier::condition(const BarrierContext& ctx) const {
  const RelativeMotion& m = ctx.motion;
  const std::optional<double> braking = ctx.vehicle.braking_deceleration(ctx.feedback);
  if (!braking || !(*braking > 0.0))
    throw std::runtime_error(std::string("barrier stopping_distance: vehicle ") + ctx.vehicle.name() +
                             " states no positive braking deceleration");
  const double a_b = braking_scale_ * *braking;
  const double reach = safety_reach(distance_, buffer_, estimate_sigmas_, ctx.feedback.covariance);
  const double r = m.position.norm();
  const Eigen::Vector3d n = m.position / r;
  const double v_c = -n.dot(m.velocity);
  const double s = std::max(0.0, v_c + speed_margin_);
  const double stopping = s * s / (2.0 * a_b);
  VelocityTerms velocity;
  velocity.linear = n + (s / (a_b * r)) * (m.velocity + v_c * n);
  const double drift = velocity.linear.dot(m.velocity) + gain_ * (r - reach - stopping);
  return motion_condition(m, r - distance_ - stopping, drift, (s / a_b) * n, velocity);
}

std::unique_ptr<Barrier> StoppingDistanceBarrierPart::build(const Params& p, const BarrierBuildContext&) {
  return std::make_unique<StoppingDistanceBarrier>(p.distance, p.buffer, p.gain, softness_of(p), p.estimate_sigmas,
                                                   p.braking_scale, p.speed_margin);
}

}  // namespace obs_track
