#include "obs_track/control/glider_cbf_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <Eigen/Geometry>
#include <nlopt.hpp>
#include <optional>

#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/math/halfspace_box_qp.hpp"
#include "obs_track/math/small_qp.hpp"
#include "obs_track/vehicles/glider.hpp"
#include "obs_track/vehicles/glider_model.hpp"

namespace obs_track {

namespace {

using Index = GliderFeedbackIndex;

// D' at body acceleration v_dot (everything else fixed).
struct DeterminantRate {
  Eigen::Matrix3d R;
  Eigen::Vector3d v, w;
  Eigen::Vector2d rel, target_acc;
  double operator()(const Eigen::Vector3d& v_dot) const {
    const Eigen::Vector2d a = (R * (w.cross(v) + v_dot)).head<2>() - target_acc;
    return rel.x() * a.y() - rel.y() * a.x();
  }
};

// The 2-D problem in (m0, delta); r_p1 does not enter the constraint and stays at its nominal.
struct SlsqpProblem {
  const GliderBarrierConstraint* c;
  double m0_nom, delta_nom, m0_scale, delta_scale;
};

double objective(unsigned, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const SlsqpProblem*>(data);
  const double a = (x[0] - p->m0_nom) / p->m0_scale, b = (x[1] - p->delta_nom) / p->delta_scale;
  if (grad) {
    grad[0] = 2.0 * a / p->m0_scale;
    grad[1] = 2.0 * b / p->delta_scale;
  }
  return a * a + b * b;
}

// NLopt's convention is fc(x) <= 0: -c(u) <= 0. Scaled by the constraint's size so the solver's
// tolerance is relative.
double constraint(unsigned, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const SlsqpProblem*>(data);
  const GliderBarrierConstraint& c = *p->c;
  if (grad) {
    grad[0] = -c.c_m;
    grad[1] = -(c.c_d + 2.0 * c.c_dd * x[1]);
  }
  return -c.value(x[0], x[1]);
}

// max over the interval of c_d d + c_dd d^2 (endpoints and the vertex).
double best_delta(const GliderBarrierConstraint& c, double lo, double hi) {
  double best = lo;
  auto f = [&](double d) { return c.c_d * d + c.c_dd * d * d; };
  if (f(hi) > f(best)) best = hi;
  if (c.c_dd < 0.0) {
    const double vertex = std::clamp(-c.c_d / (2.0 * c.c_dd), lo, hi);
    if (f(vertex) > f(best)) best = vertex;
  }
  return best;
}

// An input's size in the box, max |bound|: the filter weights each input's change by it.
double input_scale(const InputBox& box, int i) { return std::max(std::abs(box.lower[i]), std::abs(box.upper[i])); }

// A glider barrier's condition (gain zero on r_p1, curvature only on delta) as
// c0 + c_m m0 + c_d delta + c_dd delta^2.
GliderBarrierConstraint quadratic_in_delta(const BarrierCondition& k) {
  GliderBarrierConstraint c;
  c.c0 = k.drift;
  c.c_m = k.gain[0];
  c.c_d = k.gain[2];
  c.c_dd = k.affine() ? 0.0 : 0.5 * k.curvature(2, 2);
  return c;
}

constexpr double kFallbackPenalty = 1e6;

// One row of the several-barrier problem: hard, or soft with penalty * max(0, -c / unit)^2.
struct GliderRow {
  GliderBarrierConstraint c;
  double reach = 1.0;  // max(|c_m| m0_max, |c_d| delta_max, |c_dd| delta_max^2): the row's size over the box
  bool soft = false;
  double penalty = 0.0;
  double unit = 1.0;  // soft rows: the slack is measured in these units (reach, for relaxed hard rows)
};

struct GliderRowsProblem {
  const std::vector<GliderRow>* rows;
  double m0_nom, delta_nom, m0_scale, delta_scale;
  std::vector<double> penalties;  // one per soft row, in the order of their slack variables
  std::size_t row = 0;            // for the constraint callbacks
  std::size_t slack = 0;          // the row's slack variable (soft rows): x[2 + slack]
};

// x = [m0, delta, slacks...]: the weighted input change plus the slacks' penalties.
double rows_objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const GliderRowsProblem*>(data);
  const double a = (x[0] - p->m0_nom) / p->m0_scale, b = (x[1] - p->delta_nom) / p->delta_scale;
  double f = a * a + b * b;
  if (grad) {
    grad[0] = 2.0 * a / p->m0_scale;
    grad[1] = 2.0 * b / p->delta_scale;
  }
  for (unsigned i = 2; i < n; ++i) {
    f += p->penalties[i - 2] * x[i] * x[i];
    if (grad) grad[i] = 2.0 * p->penalties[i - 2] * x[i];
  }
  return f;
}

// NLopt's fc(x) <= 0: -(c(u) / unit + s) for a soft row, -c(u) / reach for a hard one.
double row_constraint(unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const GliderRowsProblem*>(data);
  const GliderRow& row = (*p->rows)[p->row];
  const double unit = row.soft ? row.unit : row.reach;
  if (grad) {
    for (unsigned i = 0; i < n; ++i) grad[i] = 0.0;
    grad[0] = -row.c.c_m / unit;
    grad[1] = -(row.c.c_d + 2.0 * row.c.c_dd * x[1]) / unit;
    if (row.soft) grad[2 + p->slack] = -1.0;
  }
  return -row.c.value(x[0], x[1]) / unit - (row.soft ? x[2 + p->slack] : 0.0);
}

bool meets_hard_rows(const std::vector<GliderRow>& rows, double m0, double delta) {
  for (const GliderRow& row : rows)
    if (!row.soft && row.c.value(m0, delta) < -1e-9 * row.reach) return false;
  return true;
}

// The exact QP (math/small_qp.hpp) of rows linear in x (x = [m0] at a fixed tail angle, or
// [m0, delta]): row j is offset_j + slope_j . x >= 0, divided by its unit, plus a slack per soft
// row; x within [lower, upper]. The inputs' clamped part of the solution, or nullopt when the
// hard rows cannot all hold.
std::optional<Eigen::VectorXd> solve_linear_rows(const std::vector<GliderRow>& rows, const std::vector<double>& offsets,
                                                 const std::vector<Eigen::VectorXd>& slopes, const Eigen::VectorXd& target,
                                                 const Eigen::VectorXd& weights, const Eigen::VectorXd& lower,
                                                 const Eigen::VectorXd& upper) {
  const Eigen::Index nx = target.size();
  Eigen::Index soft = 0;
  for (const GliderRow& row : rows) soft += row.soft ? 1 : 0;
  const Eigen::Index n = nx + soft, m = static_cast<Eigen::Index>(rows.size()) + 2 * nx;
  SmallQp qp;
  qp.weights = Eigen::VectorXd::Ones(n);
  qp.weights.head(nx) = weights;
  qp.target = Eigen::VectorXd::Zero(n);
  qp.target.head(nx) = target;
  qp.G = Eigen::MatrixXd::Zero(m, n);
  qp.h = Eigen::VectorXd::Zero(m);
  Eigen::Index j = 0, slack = nx;
  for (std::size_t r = 0; r < rows.size(); ++r, ++j) {
    const GliderRow& row = rows[r];
    const double unit = row.soft ? row.unit : row.reach;
    qp.G.row(j).head(nx) = slopes[r].transpose() / unit;
    qp.h[j] = -offsets[r] / unit;
    if (row.soft) {
      qp.G(j, slack) = 1.0;
      qp.weights[slack] = row.penalty;
      ++slack;
    }
  }
  for (Eigen::Index i = 0; i < nx; ++i, j += 2) {
    qp.G(j, i) = 1.0;
    qp.h[j] = lower[i];
    qp.G(j + 1, i) = -1.0;
    qp.h[j + 1] = -upper[i];
  }
  const SmallQpSolution s = solve(qp);
  if (!s.feasible) return std::nullopt;
  return Eigen::VectorXd(s.z.head(nx).cwiseMax(lower).cwiseMin(upper));
}

// The rows linearised in delta about (m0_0, delta0): the start of the SLSQP polish.
std::optional<Eigen::Vector2d> linearised_solution(const std::vector<GliderRow>& rows, double m0_0, double delta0,
                                                   const InputBox& box, double m0_scale, double delta_scale) {
  std::vector<double> offsets;
  std::vector<Eigen::VectorXd> slopes;
  for (const GliderRow& row : rows) {
    // c(u0) + c_m (m0 - m0_0) + slope (delta - delta0) >= 0
    const double slope = row.c.c_d + 2.0 * row.c.c_dd * delta0;
    offsets.push_back(row.c.value(m0_0, delta0) - row.c.c_m * m0_0 - slope * delta0);
    slopes.push_back(Eigen::Vector2d(row.c.c_m, slope));
  }
  const std::optional<Eigen::VectorXd> x =
      solve_linear_rows(rows, offsets, slopes, Eigen::Vector2d(m0_0, delta0),
                        Eigen::Vector2d(1.0 / (m0_scale * m0_scale), 1.0 / (delta_scale * delta_scale)),
                        Eigen::Vector2d(box.lower[0], box.lower[2]), Eigen::Vector2d(box.upper[0], box.upper[2]));
  if (!x) return std::nullopt;
  return Eigen::Vector2d((*x)[0], (*x)[1]);
}

// The objective at (m0, delta) with each soft row's optimal slack max(0, -c / unit).
double rows_cost(const GliderRowsProblem& p, double m0, double delta) {
  const double a = (m0 - p.m0_nom) / p.m0_scale, b = (delta - p.delta_nom) / p.delta_scale;
  double f = a * a + b * b;
  for (const GliderRow& row : *p.rows) {
    if (!row.soft) continue;
    const double s = std::max(0.0, -row.c.value(m0, delta) / row.unit);
    f += row.penalty * s * s;
  }
  return f;
}

// The best m0 at a fixed tail angle: every row is then linear in m0, and the problem in m0 and
// the slacks is solved exactly; nullopt when the hard rows cannot hold.
std::optional<double> best_m0_at(const std::vector<GliderRow>& rows, double delta, double m0_0, const InputBox& box,
                                 double m0_scale) {
  std::vector<double> offsets;
  std::vector<Eigen::VectorXd> slopes;
  for (const GliderRow& row : rows) {
    offsets.push_back(row.c.c0 + row.c.c_d * delta + row.c.c_dd * delta * delta);
    slopes.push_back(Eigen::VectorXd::Constant(1, row.c.c_m));
  }
  const std::optional<Eigen::VectorXd> x =
      solve_linear_rows(rows, offsets, slopes, Eigen::VectorXd::Constant(1, m0_0),
                        Eigen::VectorXd::Constant(1, 1.0 / (m0_scale * m0_scale)),
                        Eigen::VectorXd::Constant(1, box.lower[0]), Eigen::VectorXd::Constant(1, box.upper[0]));
  if (!x) return std::nullopt;
  return (*x)[0];
}

// SLSQP (with a slack variable per soft row) from a start; its answer when it meets every hard row.
std::optional<Eigen::Vector2d> polish(GliderRowsProblem base, const Eigen::Vector2d& start, const InputBox& box) {
  const std::vector<GliderRow>& rows = *base.rows;
  std::vector<double> x{start[0], start[1]};
  std::vector<double> lower{box.lower[0], box.lower[2]}, upper{box.upper[0], box.upper[2]};
  for (const GliderRow& row : rows) {
    if (!row.soft) continue;
    base.penalties.push_back(row.penalty);
    // The slack never needs to exceed the row's largest violation over the box.
    const double worst = std::abs(row.c.c0) + std::abs(row.c.c_m) * base.m0_scale +
                         std::abs(row.c.c_d) * base.delta_scale +
                         std::abs(row.c.c_dd) * base.delta_scale * base.delta_scale;
    lower.push_back(0.0);
    upper.push_back(worst / row.unit);
    x.push_back(std::min(upper.back(), std::max(0.0, -row.c.value(x[0], x[1]) / row.unit)));
  }
  std::vector<GliderRowsProblem> problems(rows.size(), base);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(rows_objective, &problems[0]);
  std::size_t slack = 0;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    problems[j].row = j;
    problems[j].slack = rows[j].soft ? slack++ : 0;
    opt.add_inequality_constraint(row_constraint, &problems[j], 1e-10);
  }
  opt.set_xtol_rel(1e-10);
  opt.set_maxeval(200);
  double cost = 0.0;
  try {
    opt.optimize(x, cost);
  } catch (const std::exception&) {
    return std::nullopt;  // roundoff-limited or failed
  }
  if (!meets_hard_rows(rows, x[0], x[1])) return std::nullopt;
  return Eigen::Vector2d(x[0], x[1]);
}

// The rows' problem, globally in delta: c is quadratic in delta, so the feasible set can have
// two pieces and SLSQP alone can stop in the wrong one. The exact best m0 at each of
// kDeltaGrid + 1 tail angles (and the nominal one) finds the right piece; SLSQP started there
// and at the linearised solution polishes it. The answer is the cheapest point found that meets
// every hard row; nullopt when none does.
constexpr int kDeltaGrid = 48;

std::optional<Eigen::Vector2d> solve_rows(const std::vector<GliderRow>& rows, double m0_0, double delta0,
                                          const InputBox& box) {
  const double m_scale = input_scale(box, GliderInputIndex::m0);
  const double d_scale = input_scale(box, GliderInputIndex::delta);
  const GliderRowsProblem problem{&rows, m0_0, delta0, m_scale, d_scale, {}, 0, 0};
  std::optional<Eigen::Vector2d> best;
  double best_cost = std::numeric_limits<double>::infinity();
  auto consider = [&](const std::optional<Eigen::Vector2d>& u) {
    if (!u || !meets_hard_rows(rows, (*u)[0], (*u)[1])) return;
    const double f = rows_cost(problem, (*u)[0], (*u)[1]);
    if (f < best_cost) {
      best_cost = f;
      best = u;
    }
  };
  for (int i = 0; i <= kDeltaGrid + 1; ++i) {
    const double delta =
        i > kDeltaGrid ? delta0 : box.lower[2] + (box.upper[2] - box.lower[2]) * i / static_cast<double>(kDeltaGrid);
    const std::optional<double> m0 = best_m0_at(rows, delta, m0_0, box, m_scale);
    if (m0) consider(Eigen::Vector2d(*m0, delta));
  }
  const std::optional<Eigen::Vector2d> grid_best = best;
  const std::optional<Eigen::Vector2d> start = linearised_solution(rows, m0_0, delta0, box, m_scale, d_scale);
  consider(start);
  if (grid_best) consider(polish(problem, *grid_best, box));
  if (start) consider(polish(problem, *start, box));
  return best;
}

}  // namespace

GliderBarrierConstraint glider_barrier_constraint(const GliderParams& model, const Feedback& fb, double gamma,
                                                  double margin) {
  const Eigen::VectorXd& s = fb.state;
  DeterminantRate rate;
  rate.R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  rate.v = s.segment<3>(Index::v1);
  rate.w = s.segment<3>(Index::w1);
  rate.rel = Eigen::Vector2d(s[Index::x_r], s[Index::y_r]);
  rate.target_acc = fb.target.acceleration;

  const Eigen::Vector2d vel = (rate.R * rate.v).head<2>() - fb.target.velocity;
  GliderBarrierConstraint c;
  c.D = rate.rel.x() * vel.y() - rate.rel.y() * vel.x();
  c.B = c.D * c.D;

  // v' = a + m0 g r3 / m + b delta + q delta^2 exactly, so D' has the same form.
  auto d_rate = [&](double m0, double delta) {
    return rate(glider_accelerations(model, rate.R, rate.v, rate.w, GliderInput{m0, 0.0, delta}).v_dot);
  };
  const double at0 = d_rate(0.0, 0.0), plus = d_rate(0.0, 1.0), minus = d_rate(0.0, -1.0);
  const double m_slope = d_rate(1.0, 0.0) - at0;
  c.c0 = 2.0 * c.D * at0 + gamma * (c.B - margin);
  c.c_m = 2.0 * c.D * m_slope;
  c.c_d = 2.0 * c.D * 0.5 * (plus - minus);
  c.c_dd = 2.0 * c.D * (0.5 * (plus + minus) - at0);
  return c;
}

GliderCbfFilter::GliderCbfFilter(BarrierList barriers) : barriers_(std::move(barriers)) {}

GliderCbfFilter::GliderCbfFilter(std::unique_ptr<Barrier> barrier) { barriers_.push_back(std::move(barrier)); }

GliderCbfFilter::GliderCbfFilter(const GliderParams& model, const CbfParams& params) {
  barriers_.push_back(std::make_unique<GliderDetOpBarrier>(model, params.gamma, params.barriers.det_op.margin,
                                                           BarrierSoftness{false, params.barriers.det_op.penalty}));
}

std::vector<std::string> GliderCbfFilter::barrier_names() const { return obs_track::barrier_names(barriers_); }

FilterResult GliderCbfFilter::filter(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal) {
  std::vector<BarrierCondition> conds;
  for (const auto& b : barriers_) {
    conds.push_back(b->condition(fb));
    assert(conds.back().gain.size() == 3 && conds.back().gain[1] == 0.0);
  }
  if (conds.size() != 1 || barriers_[0]->softness().soft) return enforce_all(conds, box, u_nominal);
  // The barrier's condition as c0 + c_m m0 + c_d delta + c_dd delta^2.
  const BarrierCondition& k = conds[0];
  FilterResult r = enforce(quadratic_in_delta(k), box, u_nominal);
  r.barrier = k.value;
  r.barriers = {{k.value, r.residual, 0.0, r.status == FilterStatus::active, r.status != FilterStatus::infeasible}};
  return r;
}

FilterResult GliderCbfFilter::enforce(const GliderBarrierConstraint& c, const InputBox& box,
                                      const Eigen::VectorXd& u_nominal) {
  FilterResult r;
  r.u = u_nominal.cwiseMax(box.lower).cwiseMin(box.upper);
  const double m_lo = box.lower[0], m_hi = box.upper[0], d_lo = box.lower[2], d_hi = box.upper[2];
  const double m_scale = input_scale(box, GliderInputIndex::m0);
  const double d_scale = input_scale(box, GliderInputIndex::delta);
  const double c_scale = std::max({std::abs(c.c0), std::abs(c.c_m) * m_scale, std::abs(c.c_d) * d_scale, 1e-300});
  r.residual_scale = c_scale;

  if (c.value(r.u[0], r.u[2]) >= 0.0) {
    r.status = FilterStatus::inactive;
    r.residual = c.value(r.u[0], r.u[2]);
    return r;
  }
  // Infeasible: no box point satisfies c >= 0. Apply the maximiser of c.
  const double m_best = c.c_m > 0 ? m_hi : (c.c_m < 0 ? m_lo : r.u[0]);
  const double d_best = best_delta(c, d_lo, d_hi);
  if (c.value(m_best, d_best) < 0.0) {
    r.u[0] = m_best;
    r.u[2] = d_best;
    r.status = FilterStatus::infeasible;
    r.residual = c.value(m_best, d_best);
    return r;
  }

  // Start: the exact solution with c linearised in delta about the nominal.
  HalfspaceBoxQp qp;
  qp.nominal = Eigen::Vector2d(r.u[0], r.u[2]);
  qp.weights = Eigen::Vector2d(1.0 / (m_scale * m_scale), 1.0 / (d_scale * d_scale));
  const double slope_d = c.c_d + 2.0 * c.c_dd * r.u[2];
  qp.a = Eigen::Vector2d(c.c_m, slope_d);
  qp.b = -(c.value(r.u[0], r.u[2]) - c.c_m * r.u[0] - slope_d * r.u[2]);
  qp.lower = Eigen::Vector2d(m_lo, d_lo);
  qp.upper = Eigen::Vector2d(m_hi, d_hi);
  const HalfspaceBoxQpSolution start = solve(qp);

  SlsqpProblem problem{&c, r.u[0], r.u[2], m_scale, d_scale};
  nlopt::opt opt(nlopt::LD_SLSQP, 2);
  opt.set_lower_bounds({m_lo, d_lo});
  opt.set_upper_bounds({m_hi, d_hi});
  opt.set_min_objective(objective, &problem);
  opt.add_inequality_constraint(constraint, &problem, 1e-10 * c_scale);
  opt.set_xtol_rel(1e-10);
  opt.set_maxeval(200);
  std::vector<double> x{start.u[0], start.u[1]};
  double best_cost = 0.0;
  bool solved = false;
  try {
    opt.optimize(x, best_cost);
    solved = true;
  } catch (const std::exception&) {
    solved = false;  // roundoff-limited or failed: fall back below
  }
  // Accept SLSQP's answer only when it satisfies the constraint; otherwise use a feasible
  // point: the linearised solution if it is feasible, else the maximiser of c.
  if (!solved || c.value(x[0], x[1]) < -1e-9 * c_scale) {
    if (c.value(start.u[0], start.u[1]) >= 0.0) {
      x = {start.u[0], start.u[1]};
    } else {
      x = {m_best, d_best};
    }
  }
  r.u[0] = x[0];
  r.u[2] = x[1];
  r.status = FilterStatus::active;
  r.residual = c.value(x[0], x[1]);
  return r;
}

FilterResult GliderCbfFilter::enforce_all(const std::vector<BarrierCondition>& conds, const InputBox& box,
                                          const Eigen::VectorXd& u_nominal) const {
  FilterResult r;
  r.u = u_nominal.cwiseMax(box.lower).cwiseMin(box.upper);
  const double m0_0 = r.u[0], delta0 = r.u[2];
  const double m_scale = input_scale(box, GliderInputIndex::m0);
  const double d_scale = input_scale(box, GliderInputIndex::delta);
  std::vector<GliderRow> rows;
  bool all_hold = true;
  for (std::size_t j = 0; j < conds.size(); ++j) {
    GliderRow row;
    row.c = quadratic_in_delta(conds[j]);
    row.reach = std::max({std::abs(row.c.c_m) * m_scale, std::abs(row.c.c_d) * d_scale,
                          std::abs(row.c.c_dd) * d_scale * d_scale, 1e-300});
    row.soft = barriers_[j]->softness().soft;
    row.penalty = barriers_[j]->softness().penalty;
    all_hold = all_hold && row.c.value(m0_0, delta0) >= 0.0;
    rows.push_back(row);
  }

  r.status = FilterStatus::inactive;
  if (!all_hold) {
    r.status = FilterStatus::active;
    std::optional<Eigen::Vector2d> x = solve_rows(rows, m0_0, delta0, box);
    // Give up observability first, then safety (the class comment).
    for (const bool give_up_safety : {false, true}) {
      if (x) break;
      r.status = FilterStatus::infeasible;
      for (std::size_t j = 0; j < rows.size(); ++j) {
        if (rows[j].soft || (barriers_[j]->safety() && !give_up_safety)) continue;
        rows[j].soft = true;
        rows[j].penalty = kFallbackPenalty;
        rows[j].unit = rows[j].reach;
      }
      x = solve_rows(rows, m0_0, delta0, box);
    }
    // Every row soft: the problem has no constraint but the box, so SLSQP's failure would be
    // roundoff at worst; keep the nominal then rather than a point nobody checked.
    // (Clamped: the active-set QP's solution can lie outside the box by rounding.)
    if (x) {
      r.u[0] = std::clamp((*x)[0], box.lower[0], box.upper[0]);
      r.u[2] = std::clamp((*x)[1], box.lower[2], box.upper[2]);
    }
  }

  r.barriers.resize(conds.size());
  const bool changed = r.u[0] != m0_0 || r.u[2] != delta0;
  for (std::size_t j = 0; j < conds.size(); ++j) {
    const GliderRow& row = rows[j];
    BarrierReport& rep = r.barriers[j];
    rep.value = conds[j].value;
    rep.residual = row.c.value(r.u[0], r.u[2]);
    rep.slack = barriers_[j]->softness().soft ? std::max(0.0, -rep.residual) : 0.0;
    rep.active = changed && rep.residual <= 1e-6 * row.reach;
    rep.met = rep.residual >= -1e-9 * std::max(std::abs(row.c.c0), row.reach);
  }
  if (r.status == FilterStatus::active && !changed) r.status = FilterStatus::inactive;
  r.barrier = r.barriers.empty() ? 0.0 : r.barriers[0].value;
  r.residual = r.barriers.empty() ? 0.0 : r.barriers[0].residual;
  if (!rows.empty()) r.residual_scale = std::max(std::abs(rows[0].c.c0), rows[0].reach);
  double hard = 0.0;
  for (std::size_t j = 0; j < rows.size(); ++j)
    if (!barriers_[j]->softness().soft)
      hard = std::min(hard, r.barriers[j].residual / std::max(std::abs(rows[j].c.c0), rows[j].reach));
  r.hard_relative_residual = hard;
  return r;
}

}  // namespace obs_track
