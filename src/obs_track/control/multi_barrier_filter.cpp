#include "obs_track/control/multi_barrier_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include "obs_track/math/halfspace_box_qp.hpp"
#include "obs_track/math/small_qp.hpp"

namespace obs_track {

namespace {

constexpr double kFallbackPenalty = 1e6;
constexpr double kMetTolerance = 1e-9;  // relative: the QP's solution is exact up to rounding

// The size of a condition's terms at u (|drift| + |gain u|): the run's health check judges a
// negative residual relative to it, as rounding scales with it.
double residual_scale(const BarrierCondition& c, const Eigen::VectorXd& u) {
  return std::abs(c.drift) + std::abs(c.gain.dot(u));
}

using RowSpec = MultiBarrierFilter::RowSpec;

// Builds and solves the QP for the given row specs; the slack variables follow the inputs.
SmallQpSolution solve_rows(const std::vector<BarrierCondition>& conds, const std::vector<RowSpec>& specs,
                           const InputBox& box, const Eigen::VectorXd& u_nominal) {
  const Eigen::Index nu = u_nominal.size();
  const Eigen::Index nb = static_cast<Eigen::Index>(conds.size());
  Eigen::Index ns = 0;
  for (const RowSpec& r : specs) ns += r.soft ? 1 : 0;
  // SmallQp keeps its storage inside the object: building and solving it allocates nothing.
  SmallQp qp;
  qp.weights.setOnes(nu + ns);
  qp.target.setZero(nu + ns);
  qp.target.head(nu) = u_nominal;
  qp.G.setZero(nb + 2 * nu, nu + ns);
  qp.h.setZero(nb + 2 * nu);
  Eigen::Index slack = nu;
  for (Eigen::Index j = 0; j < nb; ++j) {
    const RowSpec& r = specs[static_cast<std::size_t>(j)];
    const BarrierCondition& c = conds[static_cast<std::size_t>(j)];
    qp.G.row(j).head(nu) = c.gain.transpose() / r.scale;
    qp.h[j] = -c.drift / r.scale;
    if (r.soft) {
      qp.G(j, slack) = 1.0;
      qp.weights[slack] = r.penalty;
      ++slack;
    }
  }
  for (Eigen::Index i = 0; i < nu; ++i) {
    qp.G(nb + 2 * i, i) = 1.0;
    qp.h[nb + 2 * i] = box.lower[i];
    qp.G(nb + 2 * i + 1, i) = -1.0;
    qp.h[nb + 2 * i + 1] = -box.upper[i];
  }
  return solve(qp);
}

// A hard barrier made soft for the fallback: slack in the inputs' units, large penalty.
RowSpec relaxed(const BarrierCondition& c) {
  return {true, kFallbackPenalty, std::max(c.gain.norm(), 1e-12)};
}

}  // namespace

std::vector<std::string> MultiBarrierFilter::barrier_names() const { return obs_track::barrier_names(barriers_); }

FilterResult MultiBarrierFilter::filter(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal) {
  // The conditions and row specs live in the filter from step to step (no allocation here).
  std::vector<BarrierCondition>& conds = conditions_;
  conds.resize(barriers_.size());
  for (std::size_t j = 0; j < barriers_.size(); ++j) {
    conds[j] = barriers_[j]->condition(fb);
    assert(conds[j].affine());  // this filter's QP takes affine conditions only
  }
  FilterResult r;
  r.barriers.resize(conds.size());

  if (conds.size() == 1 && !barriers_[0]->softness().soft) {
    HalfspaceBoxQp qp;
    qp.nominal = u_nominal;
    qp.weights = Eigen::VectorXd::Ones(u_nominal.size());
    qp.a = conds[0].gain;
    qp.b = -conds[0].drift;
    qp.lower = box.lower;
    qp.upper = box.upper;
    const HalfspaceBoxQpSolution s = solve(qp);
    r.u = s.u;
    r.barrier = conds[0].value;
    r.residual = s.residual;
    r.barriers[0] = {conds[0].value, s.residual, 0.0, s.status == QpStatus::active, s.status != QpStatus::infeasible};
    r.residual_scale = residual_scale(conds[0], r.u);
    switch (s.status) {
      case QpStatus::inactive: r.status = FilterStatus::inactive; break;
      case QpStatus::active: r.status = FilterStatus::active; break;
      case QpStatus::infeasible: r.status = FilterStatus::infeasible; break;
    }
    return r;
  }

  std::vector<RowSpec>& specs = specs_;
  specs.clear();
  for (const auto& b : barriers_) specs.push_back({b->softness().soft, b->softness().penalty, 1.0});
  SmallQpSolution s = solve_rows(conds, specs, box, u_nominal);
  r.status = FilterStatus::inactive;
  if (!s.feasible) {
    r.status = FilterStatus::infeasible;
    for (std::size_t j = 0; j < conds.size(); ++j)
      if (!specs[j].soft && !barriers_[j]->safety()) specs[j] = relaxed(conds[j]);
    s = solve_rows(conds, specs, box, u_nominal);
    if (!s.feasible) {
      for (std::size_t j = 0; j < conds.size(); ++j)
        if (!specs[j].soft) specs[j] = relaxed(conds[j]);
      s = solve_rows(conds, specs, box, u_nominal);
    }
  }
  // The box alone is never empty, so the fully relaxed problem always has a solution; if the
  // solver still finds none (rounding), the run stops with this error rather than apply an
  // unfiltered input.
  if (!s.feasible)
    throw std::runtime_error("CBF filter: the QP with every barrier relaxed found no solution at t = " +
                             std::to_string(fb.t) + " s (a solver failure)");
  r.u = s.z.head(u_nominal.size());
  for (std::size_t j = 0; j < conds.size(); ++j) {
    BarrierReport& rep = r.barriers[j];
    rep.value = conds[j].value;
    rep.residual = conds[j].drift + conds[j].gain.dot(r.u);
    rep.slack = barriers_[j]->softness().soft ? std::max(0.0, -rep.residual) : 0.0;
    rep.active = s.active[j] && s.multipliers[static_cast<Eigen::Index>(j)] > 0.0;
    rep.met = rep.residual >= -kMetTolerance * residual_scale(conds[j], r.u);
    if (rep.active && r.status == FilterStatus::inactive) r.status = FilterStatus::active;
  }
  r.barrier = r.barriers.empty() ? 0.0 : r.barriers[0].value;
  r.residual = r.barriers.empty() ? 0.0 : r.barriers[0].residual;
  if (!conds.empty()) r.residual_scale = residual_scale(conds[0], r.u);
  double hard = 0.0;
  for (std::size_t j = 0; j < conds.size(); ++j)
    if (!barriers_[j]->softness().soft)
      hard = std::min(hard, r.barriers[j].residual / std::max(residual_scale(conds[j], r.u), 1e-300));
  r.hard_relative_residual = hard;
  return r;
}

}  // namespace obs_track
