#include "obs_track/control/barriers/team_information_barrier.hpp"
#include "obs_track/control/barriers/team_information_barrier_part.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/look_ahead.hpp"

namespace obs_track {

using look_ahead::others;

double team_information_share(const std::vector<Eigen::Vector2d>& relative) {
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& r : relative) {
    const double n = r.norm();
    if (!(n > 0.0)) continue;
    const Eigen::Vector2d u = r / n;
    M += u * u.transpose();
  }
  const double count = static_cast<double>(relative.size());
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  return count > 0 ? det / (0.25 * count * count) : 0.0;
}

double TeamInformationBarrier::ahead(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  const TeamView& team = *ctx.feedback.team;
  lines_.assign(1, look_ahead::relative(ctx.motion, u, horizon_).position);
  for (std::size_t k = 0; k < team.positions.size(); ++k)
    lines_.push_back(look_ahead::neighbour_relative(ctx.feedback, team.positions[k], team.velocities[k], horizon_));
  return team_information_share(lines_) - level_;
}

double TeamInformationBarrier::value(const BarrierContext& ctx) const {
  if (others(ctx) == 0) return 0.0;
  lines_.assign(1, ctx.motion.position.head<2>());
  for (const Eigen::Vector2d& p : ctx.feedback.team->positions) lines_.push_back(p - ctx.feedback.target.position);
  return team_information_share(lines_) - level_;
}

BarrierCondition TeamInformationBarrier::condition_about(const BarrierContext& ctx, const Eigen::VectorXd& u0) const {
  if (others(ctx) == 0) return look_ahead::nothing_to_keep(u0.size());
  return look_ahead::linearised([&](const Eigen::VectorXd& u) { return ahead(ctx, u); }, u0, value(ctx));
}

BarrierCondition TeamInformationBarrier::condition(const BarrierContext& ctx) const {
  return condition_about(ctx, look_ahead::about_input(ctx));
}

ExactCheck TeamInformationBarrier::exact(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  if (others(ctx) == 0) return {0.0, true};
  const double r = ahead(ctx, u);
  return {r, r >= -1e-9};
}

std::unique_ptr<Barrier> TeamInformationBarrierPart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<TeamInformationBarrier>(p.level, std::max(p.horizon, c.dt), softness_of(p));
}

}  // namespace obs_track
