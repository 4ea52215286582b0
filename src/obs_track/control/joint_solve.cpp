#include "obs_track/control/joint_solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "obs_track/control/barriers/team_information_barrier.hpp"
#include "obs_track/control/slsqp_solve.hpp"

namespace obs_track {

namespace {

// A row a . x + b >= 0 over the stacked inputs and slacks.
struct LinearRow {
  Eigen::VectorXd a;
  double b = 0.0;
  bool hard = true;
  double size = 1.0;  // what its tolerance is relative to
};

// A pair of trackers that keep a separation, with its bound and horizon.
struct Pair {
  std::size_t i = 0, j = 0;
  double distance = 0.0, horizon = 0.0;  // horizon: the time ahead of this row (a pair has a row per point)
  bool soft = false;
  double penalty = 0.0;
};

// The pair's exact condition at inputs u_i, u_j (m^2).
double pair_condition(const JointTracker& a, const JointTracker& b, const Pair& p, const Eigen::VectorXd& ua,
                      const Eigen::VectorXd& ub) {
  const Eigen::Vector2d apart = a.position - b.position;
  const Eigen::Vector2d moved = a.displacement(ua, p.horizon) - b.displacement(ub, p.horizon);
  return 2.0 * apart.dot(moved) + apart.squaredNorm() - p.distance * p.distance;
}

// The team information row: its level, horizon and softness (present false: no tracker has it).
struct Spread {
  bool present = false;
  double level = 0.0, horizon = 0.0;
  bool soft = true;
  double penalty = 0.0;
};

// The team's information share T ahead minus the level, every tracker with its own input held.
double spread_condition(const std::vector<JointTracker>& trackers, const Spread& spread,
                        const std::vector<Eigen::VectorXd>& u) {
  std::vector<Eigen::Vector2d> lines;
  for (std::size_t i = 0; i < trackers.size(); ++i) lines.push_back(trackers[i].relative_ahead(u[i], spread.horizon));
  return team_information_share(lines) - spread.level;
}

// The Jacobian of f about x by central differences, at the step look_ahead::linearised takes.
template <int Rows, class F>
Eigen::Matrix<double, Rows, Eigen::Dynamic> central_jacobian(F&& f, const Eigen::VectorXd& x) {
  Eigen::Matrix<double, Rows, Eigen::Dynamic> J(Rows, x.size());
  Eigen::VectorXd up = x, down = x;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double step = 1e-5 * (1.0 + std::abs(x[k]));
    up[k] = x[k] + step;
    down[k] = x[k] - step;
    J.col(k) = (f(up) - f(down)) / (2.0 * step);
    up[k] = down[k] = x[k];
  }
  return J;
}

// The displacement's Jacobian about u.
Eigen::Matrix<double, 2, Eigen::Dynamic> displacement_jacobian(const JointTracker& t, const Eigen::VectorXd& u,
                                                               double T) {
  return central_jacobian<2>([&](const Eigen::VectorXd& v) -> Eigen::Vector2d { return t.displacement(v, T); }, u);
}

struct Problem {
  std::vector<LinearRow> rows;
  Eigen::VectorXd target, weights, lower, upper;  // over the stacked inputs and slacks
};

// The rows of one stage, the pairs linearised about `about` (per tracker).
Problem build(const std::vector<JointTracker>& trackers, const std::vector<Pair>& pairs, const Spread& spread,
              const std::vector<Eigen::VectorXd>& about, JointStage stage, const JointSolveSettings& settings,
              const std::vector<Eigen::Index>& offset, Eigen::Index inputs) {
  struct Pending {
    LinearRow row;
    bool slack = false;
    double penalty = 0.0;
  };
  std::vector<Pending> pending;
  auto relax = [&](LinearRow row, double gain_norm) {
    // A given-up hard row: its condition divided by its gain's norm, a slack at the fallback penalty.
    const double scale = gain_norm > 0.0 ? gain_norm : 1.0;
    row.a /= scale;
    row.b /= scale;
    row.size /= scale;
    row.hard = false;
    return Pending{row, true, settings.params.fallback_penalty};
  };
  for (std::size_t i = 0; i < trackers.size(); ++i) {
    const JointTracker& t = trackers[i];
    for (const JointRow& r : t.rows) {
      LinearRow row;
      row.a = Eigen::VectorXd::Zero(inputs);
      row.a.segment(offset[i], t.start.size()) = r.condition.gain;
      row.b = r.condition.drift;
      row.size = 1.0 + std::abs(r.condition.drift) + r.condition.gain.norm();
      if (r.soft) {
        row.hard = false;
        pending.push_back({row, true, r.penalty});
        continue;
      }
      const bool give_up = stage == JointStage::all_relaxed ||
                           (stage == JointStage::observability_relaxed && !r.outranks_observability);
      pending.push_back(give_up ? relax(row, r.condition.gain.norm()) : Pending{row, false, 0.0});
    }
  }
  for (const Pair& p : pairs) {
    const JointTracker& a = trackers[p.i];
    const JointTracker& b = trackers[p.j];
    const Eigen::Vector2d apart = a.position - b.position;
    const Eigen::Matrix<double, 2, Eigen::Dynamic> Ja = displacement_jacobian(a, about[p.i], p.horizon);
    const Eigen::Matrix<double, 2, Eigen::Dynamic> Jb = displacement_jacobian(b, about[p.j], p.horizon);
    LinearRow row;
    row.a = Eigen::VectorXd::Zero(inputs);
    row.a.segment(offset[p.i], a.start.size()) = 2.0 * Ja.transpose() * apart;
    row.a.segment(offset[p.j], b.start.size()) = -2.0 * Jb.transpose() * apart;
    // The condition at the linearisation point, minus the gain times that point.
    const double at = pair_condition(a, b, p, about[p.i], about[p.j]);
    row.b = at - row.a.segment(offset[p.i], a.start.size()).dot(about[p.i]) -
            row.a.segment(offset[p.j], b.start.size()).dot(about[p.j]);
    row.size = p.distance * p.distance;
    if (p.soft) {
      row.hard = false;
      pending.push_back({row, true, p.penalty});
      continue;
    }
    pending.push_back(stage == JointStage::all_relaxed ? relax(row, row.a.norm()) : Pending{row, false, 0.0});
  }
  if (spread.present) {
    // One row over every input: central differences of the share about the trackers' inputs.
    Eigen::VectorXd at(inputs);
    for (std::size_t i = 0; i < trackers.size(); ++i) at.segment(offset[i], about[i].size()) = about[i];
    std::vector<Eigen::VectorXd> u = about;
    auto share = [&](const Eigen::VectorXd& x) -> Eigen::Matrix<double, 1, 1> {
      for (std::size_t i = 0; i < trackers.size(); ++i) u[i] = x.segment(offset[i], about[i].size());
      return Eigen::Matrix<double, 1, 1>(spread_condition(trackers, spread, u));
    };
    LinearRow row;
    row.a = central_jacobian<1>(share, at).transpose();
    row.b = spread_condition(trackers, spread, about) - row.a.dot(at);
    row.size = 1.0;  // a share, between -level and 1 - level
    if (spread.soft) {
      row.hard = false;
      pending.push_back({row, true, spread.penalty});
    } else {
      const bool give_up = stage != JointStage::all_hard;  // an observability row
      pending.push_back(give_up ? relax(row, row.a.norm()) : Pending{row, false, 0.0});
    }
  }

  Eigen::Index slacks = 0;
  for (const Pending& q : pending) slacks += q.slack ? 1 : 0;
  Problem problem;
  const Eigen::Index n = inputs + slacks;
  problem.target = Eigen::VectorXd::Zero(n);
  problem.weights = Eigen::VectorXd::Zero(n);
  problem.lower = Eigen::VectorXd::Zero(n);
  problem.upper = Eigen::VectorXd::Constant(n, 1e9);  // the slacks' (NLopt's SLSQP stalls at an infinite bound)
  for (std::size_t i = 0; i < trackers.size(); ++i) {
    const JointTracker& t = trackers[i];
    for (Eigen::Index k = 0; k < t.start.size(); ++k) {
      problem.target[offset[i] + k] = t.nominal[k];
      problem.weights[offset[i] + k] = 1.0 / (t.scale[k] * t.scale[k]);
      problem.lower[offset[i] + k] = t.lower[k];
      problem.upper[offset[i] + k] = t.upper[k];
    }
  }
  Eigen::Index slack = inputs;
  for (Pending& q : pending) {
    LinearRow row = std::move(q.row);
    row.a.conservativeResize(n);
    row.a.tail(n - inputs).setZero();
    if (q.slack) {
      row.a[slack] = 1.0;
      problem.weights[slack] = q.penalty;
      ++slack;
    }
    problem.rows.push_back(std::move(row));
  }
  return problem;
}

// A row counts as met at a residual of -kRowTolerance times its size.
constexpr double kRowTolerance = 1e-8;

struct Solved {
  Eigen::VectorXd x;
  bool error = false;
  bool hard_met = false;
  SolverReport report;
};

// In the variables z = sqrt(w) x every weight is 1: SLSQP's quasi-Newton Hessian starts at the
// identity, and with a slack's weight of 1e6 beside an input's of 1 it stalls at the start.
Problem unit_weights(const Problem& p) {
  Problem q = p;
  const Eigen::VectorXd root = p.weights.cwiseSqrt();
  q.target = p.target.cwiseProduct(root);
  q.lower = p.lower.cwiseProduct(root);
  q.upper = p.upper.cwiseProduct(root);
  q.weights.setOnes();
  for (LinearRow& r : q.rows) r.a = r.a.cwiseQuotient(root);
  return q;
}

Solved solve(const Problem& weighted, const Eigen::VectorXd& start_inputs, const JointSolveSettings& settings) {
  const Problem p = unit_weights(weighted);
  const Eigen::VectorXd root = weighted.weights.cwiseSqrt();
  const Eigen::Index n = p.target.size();
  std::vector<double> x(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < start_inputs.size(); ++k) x[static_cast<std::size_t>(k)] = start_inputs[k] * root[k];
  // Each slack at the least value that meets its row from the start.
  for (const LinearRow& r : weighted.rows) {
    for (Eigen::Index k = start_inputs.size(); k < n; ++k) {
      if (r.a[k] == 0.0) continue;
      const double rest = r.a.head(start_inputs.size()).dot(start_inputs) + r.b;
      x[static_cast<std::size_t>(k)] = std::max(0.0, -rest) / r.a[k] * root[k];
    }
  }
  // NLopt refuses a start outside the bounds (the filters' inputs are in their boxes up to rounding).
  for (Eigen::Index k = 0; k < n; ++k)
    x[static_cast<std::size_t>(k)] = std::clamp(x[static_cast<std::size_t>(k)], p.lower[k], p.upper[k]);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  std::vector<double> lower(p.lower.data(), p.lower.data() + n), upper(p.upper.data(), p.upper.data() + n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(
      [](unsigned dim, const double* z, double* grad, void* data) {
        const Problem& q = *static_cast<const Problem*>(data);
        double f = 0.0;
        for (unsigned k = 0; k < dim; ++k) {
          const double d = z[k] - q.target[k];
          f += q.weights[k] * d * d;
          if (grad) grad[k] = 2.0 * q.weights[k] * d;
        }
        return f;
      },
      const_cast<Problem*>(&p));
  std::vector<double> tolerances;
  // NLopt returns the best point that meets every row within its tolerance: one far above rounding,
  // or the optimum (its rows active, met to rounding) can lose to the start.
  for (const LinearRow& r : p.rows) tolerances.push_back(kRowTolerance * r.size);
  if (!p.rows.empty()) {
    opt.add_inequality_mconstraint(
        [](unsigned m, double* result, unsigned dim, const double* z, double* grad, void* data) {
          const Problem& q = *static_cast<const Problem*>(data);
          for (unsigned j = 0; j < m; ++j) {
            const LinearRow& r = q.rows[j];
            double v = r.b;
            for (unsigned k = 0; k < dim; ++k) v += r.a[k] * z[k];
            result[j] = -v;  // NLopt's form: c(z) <= 0
            if (grad)
              for (unsigned k = 0; k < dim; ++k) grad[j * dim + k] = -r.a[k];
          }
        },
        const_cast<Problem*>(&p), tolerances);
  }
  opt.set_xtol_rel(settings.tolerance);
  opt.set_maxeval(settings.max_evaluations);
  Solved s;
  s.report = solve_keeping_admissible(opt, x, lower, upper);
  s.error = s.report.status == SolverStatus::failed;
  s.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n).cwiseQuotient(root);
  s.hard_met = true;
  for (const LinearRow& r : weighted.rows)
    if (r.hard && r.a.dot(s.x) + r.b < -2.0 * kRowTolerance * r.size) s.hard_met = false;
  return s;
}

}  // namespace

JointOutcome solve_jointly(const std::vector<JointTracker>& trackers, const JointSolveSettings& settings) {
  JointOutcome out;
  std::vector<Eigen::Index> offset;
  Eigen::Index inputs = 0;
  Eigen::VectorXd start;
  for (const JointTracker& t : trackers) {
    offset.push_back(inputs);
    inputs += t.start.size();
    out.u.push_back(t.start);
  }
  start.resize(inputs);
  for (std::size_t i = 0; i < trackers.size(); ++i) start.segment(offset[i], trackers[i].start.size()) = trackers[i].start;
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < trackers.size(); ++i)
    for (std::size_t j = i + 1; j < trackers.size(); ++j) {
      if (trackers[i].distance <= 0.0 || trackers[j].distance <= 0.0) continue;
      const bool soft = trackers[i].separation_soft && trackers[j].separation_soft;
      const double T = std::max(trackers[i].horizon, trackers[j].horizon);
      const int points = settings.params.look_ahead_points;
      for (int k = 1; k <= points; ++k)
        pairs.push_back({i, j, std::max(trackers[i].distance, trackers[j].distance), T * k / points, soft,
                         std::max(trackers[i].separation_penalty, trackers[j].separation_penalty)});
    }
  out.pairs = static_cast<int>(pairs.size());
  Spread spread;
  for (const JointTracker& t : trackers) {
    if (!t.spread) continue;
    spread.present = true;
    spread.level = std::max(spread.level, t.spread_level);
    spread.horizon = std::max(spread.horizon, t.spread_horizon);
    spread.soft = spread.soft && t.spread_soft;
    spread.penalty = std::max(spread.penalty, t.spread_penalty);
  }
  out.spread_row = spread.present;
  auto split = [&](const Eigen::VectorXd& x) {
    std::vector<Eigen::VectorXd> u;
    for (std::size_t i = 0; i < trackers.size(); ++i) u.push_back(x.segment(offset[i], trackers[i].start.size()));
    return u;
  };
  auto least_pair = [&](const std::vector<Eigen::VectorXd>& u) {
    double least = std::numeric_limits<double>::infinity();
    for (const Pair& p : pairs) least = std::min(least, pair_condition(trackers[p.i], trackers[p.j], p, u[p.i], u[p.j]));
    return least;
  };
  // The rows that are linearisations, checked exactly: the pairs and the team information row
  // (a hard one: a soft row may be unmet).
  auto linearised_rows_met = [&](const std::vector<Eigen::VectorXd>& u) {
    for (const Pair& p : pairs)
      if (!p.soft && pair_condition(trackers[p.i], trackers[p.j], p, u[p.i], u[p.j]) < -1e-9 * p.distance * p.distance)
        return false;
    return !spread.present || spread.soft || spread_condition(trackers, spread, u) >= -1e-9;
  };
  for (JointStage stage : {JointStage::all_hard, JointStage::observability_relaxed, JointStage::all_relaxed}) {
    std::vector<Eigen::VectorXd> about = out.u;
    Solved s = solve(build(trackers, pairs, spread, about, stage, settings, offset, inputs), start, settings);
    // The displacements are not linear in u: a pair not met at the answer is taken again about it.
    if (!s.error && s.hard_met && !linearised_rows_met(split(s.x))) {
      about = split(s.x);
      Solved again = solve(build(trackers, pairs, spread, about, stage, settings, offset, inputs), start, settings);
      again.report.evaluations += s.report.evaluations;
      s = again;
    }
    out.report = s.report;
    if (s.error) {
      out.solver_error = true;
      break;
    }
    if (!s.hard_met && stage != JointStage::all_relaxed) continue;
    out.stage = stage;
    out.u = split(s.x.head(inputs));
    break;
  }
  out.pair_residual_min = pairs.empty() ? std::numeric_limits<double>::quiet_NaN() : least_pair(out.u);
  out.spread_residual = spread.present ? spread_condition(trackers, spread, out.u) : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace obs_track
