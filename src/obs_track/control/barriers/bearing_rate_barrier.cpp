#include "obs_track/control/barriers/bearing_rate_barrier.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The input the condition is taken about when the filter gives none (the statistics): zero.
Eigen::VectorXd about_input(const BarrierContext& ctx) {
  return ctx.input ? *ctx.input : Eigen::VectorXd::Zero(ctx.motion.inputs());
}

}  // namespace

double BearingRateBarrier::ahead(const RelativeMotion& m, const Eigen::VectorXd& u, double sigma) const {
  const Eigen::Vector2d v = m.velocity_at(u).head<2>(), a = m.acceleration_at(u).head<2>();
  const Eigen::Vector2d p1 = m.position.head<2>() + dt_ * v + 0.5 * dt_ * dt_ * a;
  const Eigen::Vector2d v1 = v + dt_ * a;
  return sigma * cross(p1, v1) - rate_ * p1.squaredNorm();
}

// The sense the line of sight turns in at the nominal (the input the filter linearises about):
// the barrier asks it to keep turning that way, never to reverse through zero.
double BearingRateBarrier::sense(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  const Eigen::VectorXd& at = ctx.input ? *ctx.input : u;
  const RelativeMotion& m = ctx.motion;
  const Eigen::Vector2d v = m.velocity_at(at).head<2>(), a = m.acceleration_at(at).head<2>();
  const Eigen::Vector2d p1 = m.position.head<2>() + dt_ * v + 0.5 * dt_ * dt_ * a;
  return cross(p1, v + dt_ * a) >= 0.0 ? 1.0 : -1.0;
}

BarrierCondition BearingRateBarrier::condition_about(const BarrierContext& ctx, const Eigen::VectorXd& u0) const {
  const double sigma = sense(ctx, u0);
  BarrierCondition c;
  c.value = ahead(ctx.motion, u0, sigma);
  // h is a polynomial of low degree in u: central differences at a step far above rounding.
  const Eigen::Index n = u0.size();
  c.gain.resize(n);
  Eigen::VectorXd up = u0, down = u0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double step = 1e-5 * (1.0 + std::abs(u0[j]));
    up[j] = u0[j] + step;
    down[j] = u0[j] - step;
    c.gain[j] = (ahead(ctx.motion, up, sigma) - ahead(ctx.motion, down, sigma)) / (2.0 * step);
    up[j] = down[j] = u0[j];
  }
  c.drift = c.value - c.gain.dot(u0);
  return c;
}

BarrierCondition BearingRateBarrier::condition(const BarrierContext& ctx) const {
  return condition_about(ctx, about_input(ctx));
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
