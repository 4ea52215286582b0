#include "obs_track/control/cbf_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "obs_track/control/barriers/look_ahead.hpp"
#include "obs_track/control/joint_solve.hpp"
#include "obs_track/math/halfspace_box_qp.hpp"
#include "obs_track/math/small_qp.hpp"

namespace obs_track {

namespace {

// ---------------------------------------------------------------------------------------------
// Shared pieces.

// An input's size in the box, max |bound|.
double box_scale(const InputBox& box, Eigen::Index i) { return std::max(std::abs(box.lower[i]), std::abs(box.upper[i])); }

// The objective's scale of input i: 1, or its size in the box (never 0).
double objective_scale(const CbfSolverParams& settings, const InputBox& box, Eigen::Index i) {
  if (settings.weighting == InputWeighting::unit) return 1.0;
  const double s = box_scale(box, i);
  return s > 0.0 ? s : 1.0;
}

// The worse of two solver outcomes (failed > roundoff > max_evaluations > converged > none),
// evaluations summed.
void merge(SolverReport& into, const SolverReport& other) {
  auto rank = [](SolverStatus s) {
    switch (s) {
      case SolverStatus::none: return 0;
      case SolverStatus::converged: return 1;
      case SolverStatus::max_evaluations: return 2;
      case SolverStatus::roundoff: return 3;
      case SolverStatus::failed: return 4;
    }
    return 0;
  };
  into.evaluations += other.evaluations;
  if (rank(other.status) > rank(into.status)) {
    into.status = other.status;
    into.code = other.code;
  }
}

// Runs an NLopt solve and reports how it ended; true when x is NLopt's answer (not an error).
bool run(nlopt::opt& opt, std::vector<double>& x, SolverReport& report) {
  double value = 0.0;
  SolverReport r;
  bool ok = true;
  try {
    const nlopt::result code = opt.optimize(x, value);
    r.code = static_cast<int>(code);
    r.status = code == nlopt::MAXEVAL_REACHED ? SolverStatus::max_evaluations : SolverStatus::converged;
  } catch (const nlopt::roundoff_limited&) {
    r.code = static_cast<int>(nlopt::ROUNDOFF_LIMITED);
    r.status = SolverStatus::roundoff;
    ok = false;
  } catch (const nlopt::forced_stop&) {
    r.code = static_cast<int>(nlopt::FORCED_STOP);
    r.status = SolverStatus::failed;
    ok = false;
  } catch (const std::bad_alloc&) {
    r.code = static_cast<int>(nlopt::OUT_OF_MEMORY);
    r.status = SolverStatus::failed;
    ok = false;
  } catch (const std::invalid_argument&) {
    r.code = static_cast<int>(nlopt::INVALID_ARGS);
    r.status = SolverStatus::failed;
    ok = false;
  } catch (const std::exception&) {
    r.code = static_cast<int>(nlopt::FAILURE);
    r.status = SolverStatus::failed;
    ok = false;
  }
  r.evaluations = opt.get_numevals();
  merge(report, r);
  return ok;
}

// ---------------------------------------------------------------------------------------------
// Affine conditions: the exact QP.

using RowSpec = CbfFilter::RowSpec;

// The size of a condition's terms at u (|drift| + |gain u|): the run's health check judges a
// negative residual relative to it, as rounding scales with it.
double residual_scale(const BarrierCondition& c, const Eigen::VectorXd& u) {
  return std::abs(c.drift) + std::abs(c.gain.dot(u));
}

template <class Vector>
void set_weights(Vector& weights, const CbfSolverParams& settings, const InputBox& box, Eigen::Index nu) {
  for (Eigen::Index i = 0; i < nu; ++i) {
    const double s = objective_scale(settings, box, i);
    weights[i] = settings.weighting == InputWeighting::unit ? 1.0 : 1.0 / (s * s);
  }
}

// Builds and solves the QP for the given row specs; the slack variables follow the inputs.
SmallQpSolution solve_rows(const std::vector<BarrierCondition>& conds, const std::vector<RowSpec>& specs,
                           const InputBox& box, const Eigen::VectorXd& u_nominal, const CbfSolverParams& settings) {
  const Eigen::Index nu = u_nominal.size();
  const Eigen::Index nb = static_cast<Eigen::Index>(conds.size());
  Eigen::Index ns = 0;
  for (const RowSpec& r : specs) ns += r.soft ? 1 : 0;
  // SmallQp keeps its storage inside the object: building and solving it allocates nothing.
  SmallQp qp;
  qp.weights.setOnes(nu + ns);
  set_weights(qp.weights, settings, box, nu);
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
RowSpec relaxed(const BarrierCondition& c, double penalty) { return {true, penalty, std::max(c.gain.norm(), 1e-12)}; }

// ---------------------------------------------------------------------------------------------
// Curved conditions: rows over the inputs the conditions depend on (`solved`), some of which
// carry a diagonal curvature (`curved`), the others linear.

struct Inputs {
  std::vector<Eigen::Index> solved, curved;
};

// One condition over the solved inputs: c0 + sum_i g_i x_i + sum_curved q_k x_k^2 (q = C_kk / 2).
struct Row {
  double c0 = 0.0;
  Eigen::VectorXd g, q;  // indexed by position in Inputs::solved
  double reach = 1.0;    // max_i(|g_i| b_i, |q_i| b_i^2): the row's size over the box (b: box scale)
  bool soft = false;
  double penalty = 0.0;
  double unit = 1.0;  // soft rows: the slack is measured in these units (reach, for relaxed hard rows)
};

// The problem's shared data: rows, the clamped nominal and the scales (by position in solved).
struct Curved {
  std::vector<Row> rows;
  std::vector<bool> is_curved;  // by position in solved
  Eigen::VectorXd nominal, lower, upper, box_scale, scale;
  double met_tolerance = 1e-9;
};

// The value at x (positions in solved): linear terms first, then the curved ones, in input order.
double value(const Curved& p, const Row& r, const Eigen::VectorXd& x) {
  double v = r.c0;
  for (Eigen::Index i = 0; i < x.size(); ++i) v += r.g[i] * x[i];
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (p.is_curved[static_cast<std::size_t>(i)]) v += r.q[i] * x[i] * x[i];
  return v;
}

// d value / d x_i at x.
double slope(const Curved& p, const Row& r, const Eigen::VectorXd& x, Eigen::Index i) {
  return p.is_curved[static_cast<std::size_t>(i)] ? r.g[i] + 2.0 * r.q[i] * x[i] : r.g[i];
}

bool meets_hard_rows(const Curved& p, const Eigen::VectorXd& x) {
  for (const Row& row : p.rows)
    if (!row.soft && value(p, row, x) < -p.met_tolerance * row.reach) return false;
  return true;
}

// The exact QP (math/small_qp.hpp) of rows linear in y (a subset of the solved inputs): row j is
// offset_j + slope_j . y >= 0, divided by its unit, plus a slack per soft row; y within its box.
// The inputs' clamped part of the solution, or nullopt when the hard rows cannot all hold.
std::optional<Eigen::VectorXd> solve_linear_rows(const std::vector<Row>& rows, const std::vector<double>& offsets,
                                                 const std::vector<Eigen::VectorXd>& slopes, const Eigen::VectorXd& target,
                                                 const Eigen::VectorXd& weights, const Eigen::VectorXd& lower,
                                                 const Eigen::VectorXd& upper) {
  const Eigen::Index nx = target.size();
  Eigen::Index soft = 0;
  for (const Row& row : rows) soft += row.soft ? 1 : 0;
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
    const Row& row = rows[r];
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

Eigen::VectorXd inverse_squares(const Eigen::VectorXd& s) { return s.cwiseProduct(s).cwiseInverse(); }

// The rows linearised about the nominal: the start of the SLSQP polish.
std::optional<Eigen::VectorXd> linearised_solution(const Curved& p) {
  std::vector<double> offsets;
  std::vector<Eigen::VectorXd> slopes;
  const Eigen::Index n = p.nominal.size();
  for (const Row& row : p.rows) {
    // c(x0) + sum_i slope_i (x_i - x0_i) >= 0
    Eigen::VectorXd a(n);
    double offset = value(p, row, p.nominal);
    for (Eigen::Index i = 0; i < n; ++i) {
      a[i] = slope(p, row, p.nominal, i);
      offset -= a[i] * p.nominal[i];
    }
    offsets.push_back(offset);
    slopes.push_back(a);
  }
  return solve_linear_rows(p.rows, offsets, slopes, p.nominal, inverse_squares(p.scale), p.lower, p.upper);
}

// The objective at x with each soft row's optimal slack max(0, -c / unit).
double cost(const Curved& p, const Eigen::VectorXd& x) {
  double f = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double a = (x[i] - p.nominal[i]) / p.scale[i];
    f = i == 0 ? a * a : f + a * a;
  }
  for (const Row& row : p.rows) {
    if (!row.soft) continue;
    const double s = std::max(0.0, -value(p, row, x) / row.unit);
    f += row.penalty * s * s;
  }
  return f;
}

// The best point with the curved inputs fixed at `fixed` (positions of the curved ones): every
// row is then linear in the others, and the problem in those and the slacks is solved exactly;
// nullopt when the hard rows cannot hold.
std::optional<Eigen::VectorXd> best_at(const Curved& p, const Eigen::VectorXd& fixed) {
  const Eigen::Index n = p.nominal.size();
  std::vector<Eigen::Index> lin;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!p.is_curved[static_cast<std::size_t>(i)]) lin.push_back(i);
  Eigen::VectorXd x = fixed;
  if (lin.empty()) {
    if (!meets_hard_rows(p, x)) return std::nullopt;
    return x;
  }
  const Eigen::Index nl = static_cast<Eigen::Index>(lin.size());
  std::vector<double> offsets;
  std::vector<Eigen::VectorXd> slopes;
  for (const Row& row : p.rows) {
    double offset = row.c0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.is_curved[static_cast<std::size_t>(i)]) offset += row.g[i] * fixed[i];
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.is_curved[static_cast<std::size_t>(i)]) offset += row.q[i] * fixed[i] * fixed[i];
    offsets.push_back(offset);
    Eigen::VectorXd a(nl);
    for (Eigen::Index k = 0; k < nl; ++k) a[k] = row.g[lin[static_cast<std::size_t>(k)]];
    slopes.push_back(a);
  }
  Eigen::VectorXd target(nl), weights(nl), lower(nl), upper(nl);
  for (Eigen::Index k = 0; k < nl; ++k) {
    const Eigen::Index i = lin[static_cast<std::size_t>(k)];
    target[k] = p.nominal[i];
    weights[k] = 1.0 / (p.scale[i] * p.scale[i]);
    lower[k] = p.lower[i];
    upper[k] = p.upper[i];
  }
  const std::optional<Eigen::VectorXd> y = solve_linear_rows(p.rows, offsets, slopes, target, weights, lower, upper);
  if (!y) return std::nullopt;
  for (Eigen::Index k = 0; k < nl; ++k) x[lin[static_cast<std::size_t>(k)]] = (*y)[k];
  return x;
}

// SLSQP over [x, slacks]: callbacks' data.
struct Polish {
  const Curved* p;
  std::vector<double> penalties;  // one per soft row, in the order of their slack variables
  std::size_t row = 0;            // for the constraint callbacks
  std::size_t slack = 0;          // the row's slack variable (soft rows): x[n + slack]
};

double polish_objective(unsigned n_all, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const Polish*>(data);
  const Curved& p = *d->p;
  const unsigned n = static_cast<unsigned>(p.nominal.size());
  double f = 0.0;
  for (unsigned i = 0; i < n; ++i) {
    const double a = (x[i] - p.nominal[i]) / p.scale[i];
    f = i == 0 ? a * a : f + a * a;
    if (grad) grad[i] = 2.0 * a / p.scale[i];
  }
  for (unsigned i = n; i < n_all; ++i) {
    f += d->penalties[i - n] * x[i] * x[i];
    if (grad) grad[i] = 2.0 * d->penalties[i - n] * x[i];
  }
  return f;
}

// NLopt's fc(x) <= 0: -(c(u) / unit + s) for a soft row, -c(u) / reach for a hard one.
double polish_constraint(unsigned n_all, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const Polish*>(data);
  const Curved& p = *d->p;
  const Row& row = p.rows[d->row];
  const Eigen::Index n = p.nominal.size();
  const Eigen::Map<const Eigen::VectorXd> u(x, n);
  const Eigen::VectorXd xs = u;
  const double unit = row.soft ? row.unit : row.reach;
  if (grad) {
    for (unsigned i = 0; i < n_all; ++i) grad[i] = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) grad[i] = -slope(p, row, xs, i) / unit;
    if (row.soft) grad[static_cast<std::size_t>(n) + d->slack] = -1.0;
  }
  return -value(p, row, xs) / unit - (row.soft ? x[static_cast<std::size_t>(n) + d->slack] : 0.0);
}

// SLSQP (with a slack variable per soft row) from a start; its answer when it meets every hard row.
std::optional<Eigen::VectorXd> polish(const Curved& p, const Eigen::VectorXd& start, const CbfSolverParams& settings,
                                      SolverReport& report) {
  const Eigen::Index n = start.size();
  std::vector<double> x(start.data(), start.data() + n);
  std::vector<double> lower(p.lower.data(), p.lower.data() + n), upper(p.upper.data(), p.upper.data() + n);
  Polish base{&p, {}, 0, 0};
  for (const Row& row : p.rows) {
    if (!row.soft) continue;
    base.penalties.push_back(row.penalty);
    // The slack never needs to exceed the row's largest violation over the box.
    double worst = std::abs(row.c0);
    for (Eigen::Index i = 0; i < n; ++i) worst += std::abs(row.g[i]) * p.box_scale[i];
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.is_curved[static_cast<std::size_t>(i)]) worst += std::abs(row.q[i]) * p.box_scale[i] * p.box_scale[i];
    lower.push_back(0.0);
    upper.push_back(worst / row.unit);
    x.push_back(std::min(upper.back(), std::max(0.0, -value(p, row, start) / row.unit)));
  }
  std::vector<Polish> problems(p.rows.size(), base);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(polish_objective, &problems[0]);
  std::size_t slack = 0;
  for (std::size_t j = 0; j < p.rows.size(); ++j) {
    problems[j].row = j;
    problems[j].slack = p.rows[j].soft ? slack++ : 0;
    opt.add_inequality_constraint(polish_constraint, &problems[j], settings.tolerance);
  }
  opt.set_xtol_rel(settings.tolerance);
  opt.set_maxeval(settings.max_evaluations);
  if (!run(opt, x, report)) return std::nullopt;  // roundoff-limited or failed: recorded
  const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  if (!meets_hard_rows(p, u)) return std::nullopt;
  return u;
}

// The rows' problem, globally in the curved inputs: the exact best of the others at each grid
// point (and the nominal), then SLSQP from the best of them and from the linearised solution.
// The answer is the cheapest point found that meets every hard row; nullopt when none does.
std::optional<Eigen::VectorXd> solve_curved_rows(const Curved& p, const CbfSolverParams& settings, SolverReport& report) {
  std::optional<Eigen::VectorXd> best;
  double best_cost = std::numeric_limits<double>::infinity();
  auto consider = [&](const std::optional<Eigen::VectorXd>& x) {
    if (!x || !meets_hard_rows(p, *x)) return;
    const double f = cost(p, *x);
    if (f < best_cost) {
      best_cost = f;
      best = x;
    }
  };
  std::vector<Eigen::Index> curved;
  for (Eigen::Index i = 0; i < p.nominal.size(); ++i)
    if (p.is_curved[static_cast<std::size_t>(i)]) curved.push_back(i);
  // An odometer over grid + 2 values per curved input: grid + 1 across the box, then the nominal.
  const int values = settings.grid + 2;
  std::vector<int> digit(curved.size(), 0);
  for (bool more = true; more;) {
    Eigen::VectorXd fixed = p.nominal;
    for (std::size_t k = 0; k < curved.size(); ++k) {
      const Eigen::Index i = curved[k];
      fixed[i] = digit[k] > settings.grid
                     ? p.nominal[i]
                     : p.lower[i] + (p.upper[i] - p.lower[i]) * digit[k] / static_cast<double>(settings.grid);
    }
    consider(best_at(p, fixed));
    more = false;
    for (std::size_t k = 0; k < digit.size(); ++k) {
      if (++digit[k] < values) {
        more = true;
        break;
      }
      digit[k] = 0;
    }
  }
  const std::optional<Eigen::VectorXd> grid_best = best;
  const std::optional<Eigen::VectorXd> start = linearised_solution(p);
  consider(start);
  if (grid_best) consider(polish(p, *grid_best, settings, report));
  if (start) consider(polish(p, *start, settings, report));
  return best;
}

// One hard curved row: max over the box of its condition (each input on its own, the curvature
// being diagonal: the linear ones at the bound their gain points to, the curved ones at an end
// or the vertex).
Eigen::VectorXd maximiser(const Curved& p, const Row& r) {
  Eigen::VectorXd x = p.nominal;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double lo = p.lower[i], hi = p.upper[i];
    if (!p.is_curved[static_cast<std::size_t>(i)]) {
      x[i] = r.g[i] > 0 ? hi : (r.g[i] < 0 ? lo : x[i]);
      continue;
    }
    auto f = [&](double d) { return r.g[i] * d + r.q[i] * d * d; };
    double best = lo;
    if (f(hi) > f(best)) best = hi;
    if (r.q[i] < 0.0) {
      const double vertex = std::clamp(-r.g[i] / (2.0 * r.q[i]), lo, hi);
      if (f(vertex) > f(best)) best = vertex;
    }
    x[i] = best;
  }
  return x;
}

// NLopt data of the one-row solve.
struct SingleRow {
  const Curved* p;
  const Row* row;
};

double single_objective(unsigned n, const double* x, double* grad, void* data) {
  const Curved& p = *static_cast<const SingleRow*>(data)->p;
  double f = 0.0;
  for (unsigned i = 0; i < n; ++i) {
    const double a = (x[i] - p.nominal[i]) / p.scale[i];
    f = i == 0 ? a * a : f + a * a;
    if (grad) grad[i] = 2.0 * a / p.scale[i];
  }
  return f;
}

double single_constraint(unsigned n, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const SingleRow*>(data);
  const Eigen::VectorXd xs = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] = -slope(*d->p, *d->row, xs, i);
  return -value(*d->p, *d->row, xs);
}

}  // namespace

CbfFilter::CbfFilter(BarrierList barriers, const Vehicle& vehicle, const CbfSolverParams& settings)
    : barriers_(std::move(barriers)), vehicle_(&vehicle), settings_(settings) {
  if (settings_.grid < 1) throw std::invalid_argument("CBF filter: the grid needs at least one interval");
  // The QP's capacity (math/small_qp.hpp): a variable per input and a slack per barrier, a row
  // per barrier and two per input bound. The registries fit by construction (a compile-time
  // check in sim/build_parts.cpp); a filter built by hand beyond it is refused here.
  const int nu = static_cast<int>(vehicle.input_names().size()), nb = static_cast<int>(barriers_.size());
  if (nu + nb > kSmallQpMaxVariables || nb + 2 * nu > kSmallQpMaxRows)
    throw std::invalid_argument("CBF filter: " + std::to_string(nb) + " barriers on " + std::to_string(nu) +
                                " inputs exceed its QP's capacity (" + std::to_string(kSmallQpMaxVariables) +
                                " variables, " + std::to_string(kSmallQpMaxRows) + " rows)");
  conditions_.resize(barriers_.size());
  specs_.reserve(barriers_.size());
  for (std::size_t j = 0; j < barriers_.size(); ++j)
    if (barriers_[j]->linearised()) linearised_.push_back(j);
}

std::vector<std::string> CbfFilter::barrier_names() const { return obs_track::barrier_names(barriers_); }

namespace {

// The tightest of the barriers' bounds of one kind: the largest lower bound, the least upper
// one; NaN without a barrier of that kind.
double tightest_bound(const BarrierList& barriers, RangeBound kind) {
  double d = std::numeric_limits<double>::quiet_NaN();
  for (const auto& b : barriers) {
    if (b->range_bound() != kind) continue;
    const double x = b->safety_distance();
    d = std::isnan(d) ? x : kind == RangeBound::lower ? std::max(d, x) : std::min(d, x);
  }
  return d;
}

}  // namespace

double CbfFilter::safety_distance() const { return tightest_bound(barriers_, RangeBound::lower); }

double CbfFilter::safety_max_distance() const { return tightest_bound(barriers_, RangeBound::upper); }

double CbfFilter::safety_value(const Feedback& fb) const {
  double h = std::numeric_limits<double>::quiet_NaN();
  bool any = false;
  for (const auto& b : barriers_) any = any || b->safety();
  if (!any) return h;
  const RelativeMotion motion = vehicle_->relative_motion(fb);
  const BarrierContext context{fb, motion, *vehicle_};
  for (const auto& b : barriers_)
    if (b->safety()) {
      const double v = b->value(context);
      h = std::isnan(h) ? v : std::min(h, v);
    }
  return h;
}

double CbfFilter::last_safety_value() const {
  double h = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t j = 0; j < barriers_.size() && j < conditions_.size(); ++j)
    if (barriers_[j]->safety()) h = std::isnan(h) ? conditions_[j].value : std::min(h, conditions_[j].value);
  return h;
}

bool CbfFilter::joint_part(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal,
                           const Eigen::VectorXd& u, JointTracker& out) const {
  const RelativeMotion motion = vehicle_->relative_motion(fb);
  const Eigen::Index n = u.size();
  out.nominal = u_nominal;
  out.start = u;
  out.lower = box.lower;
  out.upper = box.upper;
  out.scale.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) out.scale[i] = objective_scale(settings_, box, i);
  out.rows.clear();
  out.distance = out.horizon = 0.0;
  out.spread = false;
  for (std::size_t j = 0; j < barriers_.size(); ++j) {
    const Barrier& b = *barriers_[j];
    // The team's barriers become the joint problem's own rows: the pairs and the team's information.
    if (const std::optional<PairKeeping> keep = b.pair_keeping()) {
      out.distance = keep->distance;
      out.horizon = keep->horizon;
      out.separation_soft = b.softness().soft;
      out.separation_penalty = b.softness().penalty;
      continue;
    }
    if (const std::optional<TeamSpread> spread = b.team_spread()) {
      out.spread = true;
      out.spread_level = spread->level;
      out.spread_horizon = spread->horizon;
      out.spread_soft = b.softness().soft;
      out.spread_penalty = b.softness().penalty;
      continue;
    }
    if (!conditions_[j].affine())
      throw std::invalid_argument(std::string("team.barrier_solve: joint takes conditions affine in the input; the ") +
                                  b.name() + " barrier's is curved on this vehicle");
    out.rows.push_back({conditions_[j], b.softness().soft, b.softness().penalty, b.outranks_observability()});
  }
  // Its displacement T ahead with u held, absolute (the separation barrier's look-ahead).
  const TargetState q = fb.target;
  out.position = motion.position.head<2>() + q.position;
  out.displacement = [motion, q](const Eigen::VectorXd& input, double T) -> Eigen::Vector2d {
    return look_ahead::relative(motion, input, T).position + T * q.velocity + 0.5 * T * T * q.acceleration -
           motion.position.head<2>();
  };
  out.relative_ahead = [motion](const Eigen::VectorXd& input, double T) -> Eigen::Vector2d {
    return look_ahead::relative(motion, input, T).position;
  };
  return true;
}

FilterResult CbfFilter::filter(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal) {
  FilterResult r;
  filter_into(fb, box, u_nominal, r);
  return r;
}

void CbfFilter::filter_into(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal,
                            FilterResult& out) {
  const RelativeMotion motion = vehicle_->relative_motion(fb);
  const bool checked = !linearised_.empty();
  if (checked) clamped_nominal_ = u_nominal.cwiseMax(box.lower).cwiseMin(box.upper);
  const BarrierContext context{fb, motion, *vehicle_, checked ? &box : nullptr, checked ? &clamped_nominal_ : nullptr};
  for (std::size_t j = 0; j < barriers_.size(); ++j) conditions_[j] = barriers_[j]->condition(context);
  solve_conditions(fb, box, u_nominal, motion, out);
  if (checked) check_linearised(context, box, u_nominal, motion, out);
  // "inactive" says that u_nominal meets every condition. A filter that kept it while a
  // condition is not met did not: it relaxed a soft one (it acted) or failed a hard one.
  if (out.status == FilterStatus::inactive) {
    for (std::size_t j = 0; j < out.barriers.size(); ++j) {
      if (out.barriers[j].met) continue;
      if (!barriers_[j]->softness().soft) {
        out.status = FilterStatus::infeasible;
        break;
      }
      out.status = FilterStatus::active;
    }
  }
}

void CbfFilter::solve_conditions(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal,
                                 const RelativeMotion& motion, FilterResult& out) {
  bool affine_only = true;
  for (const BarrierCondition& c : conditions_) affine_only = affine_only && c.affine();
  if (affine_only) {
    affine(fb, box, u_nominal, out);
    return;
  }
  out = curved(fb, box, u_nominal, motion);
}

void CbfFilter::check_linearised(const BarrierContext& context, const InputBox& box, const Eigen::VectorXd& u_nominal,
                                 const RelativeMotion& motion, FilterResult& out) {
  // Newton-like passes: re-linearise each failing condition about the input found and solve
  // again, at most kRelinearisations times.
  constexpr int kRelinearisations = 2;
  auto all_met = [&](const Eigen::VectorXd& u, double& worst) {
    bool met = true;
    worst = std::numeric_limits<double>::infinity();
    for (const std::size_t j : linearised_) {
      const ExactCheck e = barriers_[j]->exact(context, u);
      met = met && e.met;
      worst = std::min(worst, e.residual);
    }
    return met;
  };
  double worst = 0.0;
  bool met = all_met(out.u, worst);
  for (int pass = 0; pass < kRelinearisations && !met; ++pass) {
    const Eigen::VectorXd about = out.u;
    for (const std::size_t j : linearised_) conditions_[j] = barriers_[j]->condition_about(context, about);
    solve_conditions(context.feedback, box, u_nominal, motion, out);
    met = all_met(out.u, worst);
  }
  if (!met) {
    // The fallback: each barrier's own input (the backup law's), which meets its exact condition
    // wherever its h >= 0, and on the segment from the input found to it the point nearest the
    // input found that meets every checked condition (bisection: the fallback itself, then
    // kBisections halvings of the distance to it). Of the segments the one nearest the nominal; if
    // no candidate meets them, one that meets the barriers that outrank observability (the team's
    // separation) before one that does not, then the one with the largest least residual.
    constexpr int kBisections = 4;
    const Eigen::VectorXd found = out.u;
    auto ranked_met = [&](const Eigen::VectorXd& u) {
      for (const std::size_t j : linearised_)
        if (barriers_[j]->outranks_observability() && !barriers_[j]->exact(context, u).met) return false;
      return true;
    };
    Eigen::VectorXd best = out.u;
    double best_worst = worst;
    bool best_met = false;
    bool best_ranked = ranked_met(out.u);
    double best_cost = std::numeric_limits<double>::infinity();
    auto cost_of = [&](const Eigen::VectorXd& u) {
      double cost = 0.0;
      for (Eigen::Index i = 0; i < u.size(); ++i) {
        const double a = (u[i] - u_nominal[i]) / objective_scale(settings_, box, i);
        cost += a * a;
      }
      return cost;
    };
    auto consider = [&](const Eigen::VectorXd& u, bool m, double w) {
      const double cost = cost_of(u);
      const bool ranked = m || ranked_met(u);
      if ((m && (!best_met || cost < best_cost)) ||
          (!m && !best_met && ((ranked && !best_ranked) || (ranked == best_ranked && w > best_worst)))) {
        best = u;
        best_worst = w;
        best_met = m;
        best_ranked = ranked;
        best_cost = cost;
      }
    };
    // The candidates: each checked barrier's fallback input, and the box point that maximises
    // its last linearised row (the corner its gains point to: where recovery is asked for inside
    // the buffer, the QP's relaxed answer trades the row against the nominal instead).
    std::vector<Eigen::VectorXd> candidates;
    for (const std::size_t j : linearised_) {
      candidates.push_back(barriers_[j]->fallback_input(context));
      const BarrierCondition& c = conditions_[j];
      Eigen::VectorXd corner = found;
      for (Eigen::Index i = 0; i < corner.size() && i < c.gain.size(); ++i)
        if (c.gain[i] != 0.0) corner[i] = c.gain[i] > 0.0 ? box.upper[i] : box.lower[i];
      candidates.push_back(corner);
    }
    for (const Eigen::VectorXd& fallback : candidates) {
      if (fallback.size() != found.size()) continue;
      double w = 0.0;
      if (!all_met(fallback, w)) {
        consider(fallback, false, w);
        continue;
      }
      double lo = 0.0, hi = 1.0, hi_worst = w;
      for (int k = 0; k < kBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        const Eigen::VectorXd u = found + mid * (fallback - found);
        if (all_met(u, w)) {
          hi = mid;
          hi_worst = w;
        } else {
          lo = mid;
        }
      }
      consider(found + hi * (fallback - found), true, hi_worst);
    }
    out.u = best;
  }
  // The reports at the applied input: the checked conditions' exact residuals, the others' rows.
  double hard = 0.0;
  bool hard_unmet = false;
  for (std::size_t j = 0; j < barriers_.size(); ++j) {
    const BarrierCondition& c = conditions_[j];
    BarrierReport& rep = out.barriers[j];
    const bool soft = barriers_[j]->softness().soft;
    double scale = residual_scale(c, out.u);
    if (barriers_[j]->linearised()) {
      const ExactCheck e = barriers_[j]->exact(context, out.u);
      rep.residual = e.residual;
      rep.met = e.met;
      // met within the barrier's own tolerance: never a violation for the run's health check
      scale = std::max(scale, std::abs(e.residual));
    } else {
      rep.residual = c.at(out.u);
      rep.met = rep.residual >= -settings_.met_tolerance * std::max(scale, 1e-300);
    }
    rep.value = c.value;
    rep.slack = soft ? std::max(0.0, -rep.residual) : 0.0;
    if (!soft) {
      hard_unmet = hard_unmet || !rep.met;
      if (rep.met) continue;
      hard = std::min(hard, rep.residual / std::max(scale, 1e-300));
    }
  }
  if (hard_unmet) out.status = FilterStatus::infeasible;
  else if (out.status == FilterStatus::infeasible) out.status = FilterStatus::active;
  out.hard_relative_residual = hard;
  if (!out.barriers.empty()) {
    out.barrier = out.barriers[0].value;
    out.residual = out.barriers[0].residual;
    out.residual_scale = std::max(residual_scale(conditions_[0], out.u), 1e-300);
  }
}

void CbfFilter::affine(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal, FilterResult& r) {
  std::vector<BarrierCondition>& conds = conditions_;
  // Every field as a fresh FilterResult has it; u and the reports keep their storage.
  r.status = FilterStatus::off;
  r.barrier = 0.0;
  r.residual = 0.0;
  r.residual_scale = 1.0;
  r.hard_relative_residual.reset();
  r.solve = SolverReport{};
  r.barriers.resize(conds.size());

  if (conds.size() == 1 && !barriers_[0]->softness().soft) {
    HalfspaceBoxQp qp;
    qp.nominal = u_nominal;
    qp.weights = Eigen::VectorXd::Ones(u_nominal.size());
    set_weights(qp.weights, settings_, box, u_nominal.size());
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
    return;
  }

  std::vector<RowSpec>& specs = specs_;
  specs.clear();
  for (const auto& b : barriers_) specs.push_back({b->softness().soft, b->softness().penalty, 1.0});
  SmallQpSolution s = solve_rows(conds, specs, box, u_nominal, settings_);
  r.status = FilterStatus::inactive;
  if (!s.feasible) {
    r.status = FilterStatus::infeasible;
    for (std::size_t j = 0; j < conds.size(); ++j)
      if (!specs[j].soft && !barriers_[j]->outranks_observability()) specs[j] = relaxed(conds[j], settings_.fallback_penalty);
    s = solve_rows(conds, specs, box, u_nominal, settings_);
    if (!s.feasible) {
      for (std::size_t j = 0; j < conds.size(); ++j)
        if (!specs[j].soft) specs[j] = relaxed(conds[j], settings_.fallback_penalty);
      s = solve_rows(conds, specs, box, u_nominal, settings_);
    }
  }
  // The box alone is never empty, so the fully relaxed problem always has a solution; if the
  // solver still finds none (rounding), the run stops with this error rather than apply an
  // unfiltered input.
  if (!s.feasible)
    throw std::runtime_error("CBF filter: the QP with every barrier relaxed found no solution at t = " +
                             std::to_string(fb.t) + " s (a solver failure)");
  r.u = s.z.head(u_nominal.size());
  // Each condition's gain . u once: its residual and its residual_scale share it.
  double hard = 0.0;
  for (std::size_t j = 0; j < conds.size(); ++j) {
    BarrierReport& rep = r.barriers[j];
    const double gain_u = conds[j].gain.dot(r.u);
    const double scale = std::abs(conds[j].drift) + std::abs(gain_u);  // residual_scale(conds[j], r.u)
    rep.value = conds[j].value;
    rep.residual = conds[j].drift + gain_u;
    const bool soft = barriers_[j]->softness().soft;
    rep.slack = soft ? std::max(0.0, -rep.residual) : 0.0;
    rep.active = s.active[j] && s.multipliers[static_cast<Eigen::Index>(j)] > 0.0;
    rep.met = rep.residual >= -settings_.met_tolerance * scale;
    if (rep.active && r.status == FilterStatus::inactive) r.status = FilterStatus::active;
    if (j == 0) r.residual_scale = scale;
    if (!soft) hard = std::min(hard, rep.residual / std::max(scale, 1e-300));
  }
  r.barrier = r.barriers.empty() ? 0.0 : r.barriers[0].value;
  r.residual = r.barriers.empty() ? 0.0 : r.barriers[0].residual;
  r.hard_relative_residual = hard;
  return;
}

FilterResult CbfFilter::curved(const Feedback& /*feedback*/, const InputBox& box, const Eigen::VectorXd& u_nominal,
                               const RelativeMotion& motion) const {
  const std::vector<BarrierCondition>& conds = conditions_;
  const Eigen::Index nu = u_nominal.size();
  // The inputs the conditions depend on, from the motion's structure (a column of its gains or
  // curvatures) and the conditions' own gains; the curved ones have a curvature on the diagonal.
  Inputs in;
  for (Eigen::Index i = 0; i < nu; ++i) {
    bool used = !motion.acceleration_gain.col(i).isZero(0.0) ||
                (motion.velocity_gain.size() != 0 && !motion.velocity_gain.col(i).isZero(0.0));
    bool curved = false;
    for (const Eigen::MatrixXd& C : motion.acceleration_curvature)
      if (C.size() != 0 && (!C.row(i).isZero(0.0))) curved = true;
    for (const BarrierCondition& c : conds) {
      used = used || c.gain[i] != 0.0;
      if (!c.affine()) {
        for (Eigen::Index k = 0; k < nu; ++k)
          if (k != i && c.curvature(i, k) != 0.0)
            throw std::logic_error("CBF filter: a condition's curvature couples two inputs; the filter takes a diagonal one");
        curved = curved || c.curvature(i, i) != 0.0;
      }
    }
    if (used || curved) in.solved.push_back(i);
    if (curved) in.curved.push_back(i);
  }

  FilterResult r;
  r.u = u_nominal.cwiseMax(box.lower).cwiseMin(box.upper);
  Curved p;
  p.met_tolerance = settings_.met_tolerance;
  const Eigen::Index n = static_cast<Eigen::Index>(in.solved.size());
  p.nominal.resize(n);
  p.lower.resize(n);
  p.upper.resize(n);
  p.box_scale.resize(n);
  p.scale.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = in.solved[static_cast<std::size_t>(k)];
    p.nominal[k] = r.u[i];
    p.lower[k] = box.lower[i];
    p.upper[k] = box.upper[i];
    p.box_scale[k] = box_scale(box, i);
    p.scale[k] = objective_scale(settings_, box, i);
    p.is_curved.push_back(std::find(in.curved.begin(), in.curved.end(), i) != in.curved.end());
  }
  for (std::size_t j = 0; j < conds.size(); ++j) {
    const BarrierCondition& c = conds[j];
    Row row;
    row.c0 = c.drift;
    row.g.resize(n);
    row.q = Eigen::VectorXd::Zero(n);
    row.reach = 1e-300;
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Index i = in.solved[static_cast<std::size_t>(k)];
      row.g[k] = c.gain[i];
      if (!c.affine()) row.q[k] = 0.5 * c.curvature(i, i);
    }
    for (Eigen::Index k = 0; k < n; ++k) row.reach = std::max(row.reach, std::abs(row.g[k]) * p.box_scale[k]);
    for (Eigen::Index k = 0; k < n; ++k)
      if (p.is_curved[static_cast<std::size_t>(k)])
        row.reach = std::max(row.reach, std::abs(row.q[k]) * p.box_scale[k] * p.box_scale[k]);
    row.soft = barriers_[j]->softness().soft;
    row.penalty = barriers_[j]->softness().penalty;
    p.rows.push_back(row);
  }
  auto apply = [&](const Eigen::VectorXd& x) {
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Index i = in.solved[static_cast<std::size_t>(k)];
      r.u[i] = std::clamp(x[k], box.lower[i], box.upper[i]);
    }
  };

  if (conds.size() == 1 && !barriers_[0]->softness().soft) {
    // One hard curved row: the one-constraint solve.
    const Row& row = p.rows[0];
    double c_scale = std::max(std::abs(row.c0), 1e-300);
    for (Eigen::Index k = 0; k < n; ++k) c_scale = std::max(c_scale, std::abs(row.g[k]) * p.box_scale[k]);
    r.residual_scale = c_scale;
    r.barrier = conds[0].value;
    const double at_nominal = value(p, row, p.nominal);
    if (at_nominal >= 0.0) {
      r.status = FilterStatus::inactive;
      r.residual = at_nominal;
    } else {
      const Eigen::VectorXd best = maximiser(p, row);
      if (value(p, row, best) < 0.0) {
        // Infeasible: no box point satisfies c >= 0. Apply the maximiser of c.
        r.status = FilterStatus::infeasible;
        r.residual = value(p, row, best);
        for (Eigen::Index k = 0; k < n; ++k) r.u[in.solved[static_cast<std::size_t>(k)]] = best[k];
      } else {
        // Start: the exact solution with c linearised about the nominal.
        HalfspaceBoxQp qp;
        qp.nominal = p.nominal;
        qp.weights = inverse_squares(p.scale);
        qp.a.resize(n);
        double offset = at_nominal;
        for (Eigen::Index k = 0; k < n; ++k) {
          qp.a[k] = slope(p, row, p.nominal, k);
          offset -= qp.a[k] * p.nominal[k];
        }
        qp.b = -offset;
        qp.lower = p.lower;
        qp.upper = p.upper;
        const HalfspaceBoxQpSolution start = solve(qp);

        SingleRow data{&p, &row};
        nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
        opt.set_lower_bounds(std::vector<double>(p.lower.data(), p.lower.data() + n));
        opt.set_upper_bounds(std::vector<double>(p.upper.data(), p.upper.data() + n));
        opt.set_min_objective(single_objective, &data);
        opt.add_inequality_constraint(single_constraint, &data, settings_.tolerance * c_scale);
        opt.set_xtol_rel(settings_.tolerance);
        opt.set_maxeval(settings_.max_evaluations);
        std::vector<double> x(start.u.data(), start.u.data() + n);
        const bool solved = run(opt, x, r.solve);
        Eigen::VectorXd xs = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
        // Accept SLSQP's answer only when it satisfies the constraint; otherwise use a checked
        // point: with grid_on_solver_error the grid-then-polish solve of the general case (below)
        // if it finds one; else the linearised solution if it is feasible, else the maximiser of
        // c, which can be far from the nominal (the default, as before the one filter core).
        if (!solved || value(p, row, xs) < -settings_.met_tolerance * c_scale) {
          const std::optional<Eigen::VectorXd> rows =
              settings_.grid_on_solver_error ? solve_curved_rows(p, settings_, r.solve) : std::nullopt;
          if (rows) {
            xs = rows->cwiseMax(p.lower).cwiseMin(p.upper);
          } else {
            xs = value(p, row, start.u) >= 0.0 ? Eigen::VectorXd(start.u) : best;
          }
        }
        for (Eigen::Index k = 0; k < n; ++k) r.u[in.solved[static_cast<std::size_t>(k)]] = xs[k];
        r.status = FilterStatus::active;
        r.residual = value(p, row, xs);
      }
    }
    r.barriers = {{conds[0].value, r.residual, 0.0, r.status == FilterStatus::active,
                   r.status != FilterStatus::infeasible}};
    return r;
  }

  bool all_hold = true;
  for (const Row& row : p.rows) all_hold = all_hold && value(p, row, p.nominal) >= 0.0;
  r.status = FilterStatus::inactive;
  if (!all_hold) {
    r.status = FilterStatus::active;
    std::optional<Eigen::VectorXd> x = solve_curved_rows(p, settings_, r.solve);
    // Give up observability first, then safety (the header).
    for (const bool give_up_safety : {false, true}) {
      if (x) break;
      r.status = FilterStatus::infeasible;
      for (std::size_t j = 0; j < p.rows.size(); ++j) {
        if (p.rows[j].soft || (barriers_[j]->outranks_observability() && !give_up_safety)) continue;
        p.rows[j].soft = true;
        p.rows[j].penalty = settings_.fallback_penalty;
        p.rows[j].unit = p.rows[j].reach;
      }
      x = solve_curved_rows(p, settings_, r.solve);
    }
    // Every row soft: the problem has no constraint but the box, so a failure would be
    // roundoff at worst; keep the nominal then rather than a point nobody checked.
    // (Clamped: the active-set QP's solution can lie outside the box by rounding.)
    if (x) apply(*x);
  }

  r.barriers.resize(conds.size());
  Eigen::VectorXd applied(n);
  bool changed = false;
  for (Eigen::Index k = 0; k < n; ++k) {
    applied[k] = r.u[in.solved[static_cast<std::size_t>(k)]];
    changed = changed || applied[k] != p.nominal[k];
  }
  for (std::size_t j = 0; j < conds.size(); ++j) {
    const Row& row = p.rows[j];
    BarrierReport& rep = r.barriers[j];
    rep.value = conds[j].value;
    rep.residual = value(p, row, applied);
    rep.slack = barriers_[j]->softness().soft ? std::max(0.0, -rep.residual) : 0.0;
    rep.active = changed && rep.residual <= 1e-6 * row.reach;
    rep.met = rep.residual >= -settings_.met_tolerance * std::max(std::abs(row.c0), row.reach);
  }
  if (r.status == FilterStatus::active && !changed) r.status = FilterStatus::inactive;
  r.barrier = r.barriers.empty() ? 0.0 : r.barriers[0].value;
  r.residual = r.barriers.empty() ? 0.0 : r.barriers[0].residual;
  if (!p.rows.empty()) r.residual_scale = std::max(std::abs(p.rows[0].c0), p.rows[0].reach);
  double hard = 0.0;
  for (std::size_t j = 0; j < p.rows.size(); ++j)
    if (!barriers_[j]->softness().soft)
      hard = std::min(hard, r.barriers[j].residual / std::max(std::abs(p.rows[j].c0), p.rows[j].reach));
  r.hard_relative_residual = hard;
  return r;
}

}  // namespace obs_track
