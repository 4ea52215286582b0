#include "obs_track/control/barriers/separation_barrier.hpp"
#include "obs_track/control/barriers/separation_barrier_part.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "obs_track/control/barriers/look_ahead.hpp"

namespace obs_track {

using look_ahead::others;

double SeparationBarrier::ahead(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  const TeamView& team = *ctx.feedback.team;
  const TargetState& q = ctx.feedback.target;
  // This tracker's position now and T ahead with u held, absolute; its displacement.
  const Eigen::Vector2d now = ctx.motion.position.head<2>() + q.position;
  const Eigen::Vector2d ahead = look_ahead::relative(ctx.motion, u, horizon_).position + q.position +
                                horizon_ * q.velocity + 0.5 * horizon_ * horizon_ * q.acceleration;
  const Eigen::Vector2d moved = ahead - now;
  const double d2 = distance_ * distance_;
  // Each pair's condition, then their smooth minimum (below the least of them, so that meeting it
  // meets every one): one row that sees every other tracker.
  conditions_.resize(team.positions.size());
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < team.positions.size(); ++k) {
    const Eigen::Vector2d apart = now - team.positions[k];
    conditions_[k] = 2.0 * apart.dot(moved) + 0.5 * (apart.squaredNorm() - d2);
    least = std::min(least, conditions_[k]);
  }
  const double kappa = kSharpness / d2;
  double sum = 0.0;
  for (double c : conditions_) sum += std::exp(-kappa * (c - least));
  return least - std::log(sum) / kappa;
}

double SeparationBarrier::value(const BarrierContext& ctx) const {
  if (others(ctx) == 0) return 0.0;
  const TeamView& team = *ctx.feedback.team;
  const Eigen::Vector2d p = ctx.motion.position.head<2>();
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& position : team.positions)
    least = std::min(least, (p - (position - ctx.feedback.target.position)).squaredNorm());
  return least - distance_ * distance_;
}

BarrierCondition SeparationBarrier::condition_about(const BarrierContext& ctx, const Eigen::VectorXd& u0) const {
  if (others(ctx) == 0) return look_ahead::nothing_to_keep(u0.size());
  return look_ahead::linearised([&](const Eigen::VectorXd& u) { return ahead(ctx, u); }, u0, value(ctx));
}

BarrierCondition SeparationBarrier::condition(const BarrierContext& ctx) const {
  return condition_about(ctx, look_ahead::about_input(ctx));
}

ExactCheck SeparationBarrier::exact(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  if (others(ctx) == 0) return {0.0, true};
  const double r = ahead(ctx, u);
  return {r, r >= -1e-9 * distance_ * distance_};  // h's own scale
}

Eigen::VectorXd SeparationBarrier::fallback_input(const BarrierContext& ctx) const {
  const Eigen::Index n = ctx.motion.inputs();
  if (!ctx.box) return Eigen::VectorXd::Zero(n);
  return Eigen::VectorXd::Zero(n).cwiseMax(ctx.box->lower).cwiseMin(ctx.box->upper);
}

std::unique_ptr<Barrier> SeparationBarrierPart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<SeparationBarrier>(p.distance, std::max(p.horizon, c.dt), softness_of(p));
}

}  // namespace obs_track
