#include "obs_track/control/barriers/bearing_rate_barrier.hpp"
#include "obs_track/control/barriers/bearing_rate_barrier_part.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/look_ahead.hpp"

namespace obs_track {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double BearingRateBarrier::ahead(const RelativeMotion& m, const Eigen::VectorXd& u, double sigma) const {
  const look_ahead::Ahead r = look_ahead::relative(m, u, dt_);
  return sigma * cross(r.position, r.velocity) - rate_ * r.position.squaredNorm();
}

// The sense the line of sight turns in at the nominal (the input the filter linearises about):
// the barrier asks it to keep turning that way, never to reverse through zero.
double BearingRateBarrier::sense(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  const Eigen::VectorXd& at = ctx.input ? *ctx.input : u;
  const look_ahead::Ahead r = look_ahead::relative(ctx.motion, at, dt_);
  return cross(r.position, r.velocity) >= 0.0 ? 1.0 : -1.0;
}

BarrierCondition BearingRateBarrier::condition_about(const BarrierContext& ctx, const Eigen::VectorXd& u0) const {
  const double sigma = sense(ctx, u0);
  return look_ahead::linearised([&](const Eigen::VectorXd& u) { return ahead(ctx.motion, u, sigma); }, u0,
                                ahead(ctx.motion, u0, sigma));
}

BarrierCondition BearingRateBarrier::condition(const BarrierContext& ctx) const {
  return condition_about(ctx, look_ahead::about_input(ctx));
}

ExactCheck BearingRateBarrier::exact(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  const double r = ahead(ctx.motion, u, sense(ctx, u));
  const double scale = rate_ * ctx.motion.position.head<2>().squaredNorm();
  return {r, r >= -1e-9 * std::max(scale, 1e-12)};
}

std::unique_ptr<Barrier> BearingRatePart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<BearingRateBarrier>(p.rate, std::max(p.horizon, c.dt), softness_of(p));
}

}  // namespace obs_track
