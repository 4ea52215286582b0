#include "obs_track/vehicles/unicycle/unicycle_observability_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <unsupported/Eigen/AutoDiff>

#include "obs_track/control/slsqp_solve.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"

namespace obs_track {

namespace {

// Derivative vectors: on the stack up to 20 inputs (horizon 10), on the heap beyond.
using SmallAD = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 20, 1>>;
using LargeAD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

template <class S>
constexpr bool is_autodiff = std::is_same_v<S, SmallAD> || std::is_same_v<S, LargeAD>;

template <class S>
S horizon_cost(const ObservabilityMpcParams& p, const Feedback& fb, double dt, const std::vector<S>& z) {
  const Eigen::Vector2d vt = fb.target.velocity;
  Vector4<S> s;
  for (int i = 0; i < 4; ++i) s[i] = S(fb.state[i]);
  S cost = S(0.0);
  if constexpr (is_autodiff<S>) {
    const Eigen::Index n = static_cast<Eigen::Index>(z.size());
    for (int i = 0; i < 4; ++i) s[i].derivatives().setZero(n);
    cost.derivatives().setZero(n);
  }
  for (int j = 0; j < p.horizon; ++j) {
    s = unicycle_free_step<S>(s, z[2 * j], z[2 * j + 1], dt);
    // The target moves at its current velocity over the horizon (no future knowledge).
    s[0] -= vt.x() * dt;
    s[1] -= vt.y() * dt;
    using std::cos;
    using std::sin;
    const S vxr = s[3] * cos(s[2]) - vt.x(), vyr = s[3] * sin(s[2]) - vt.y();
    // (1 - beta) O_j with O = -B or -C^{-1}(O_p).
    S observability_term;
    if (p.metric == ObservabilityMetric::barrier) {
      const S D = s[0] * vyr - s[1] * vxr;
      observability_term = -(1.0 - p.beta) * D * D;
    } else {
      observability_term = -(1.0 - p.beta) * inverse_condition_number_2x2_smooth<S>(s[0], s[1], vxr, vyr);
    }
    cost += dt * (p.beta * (s[0] * s[0] + s[1] * s[1]) + observability_term);
  }
  return cost;
}

struct SolverData {
  const ObservabilityMpcParams* params;
  const Feedback* feedback;
  double dt;
  double scale = 1.0;  // SLSQP minimises scale * cost (method fast); 1 keeps the reference bit for bit
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const SolverData*>(data);
  std::vector<double> z(x, x + n);
  std::vector<double> g;
  const double f = observability_mpc_cost(*d->params, *d->feedback, d->dt, z, grad ? &g : nullptr);
  if (d->scale == 1.0) {
    if (grad) std::copy(g.begin(), g.end(), grad);
    return f;
  }
  if (grad) std::transform(g.begin(), g.end(), grad, [&](double gi) { return d->scale * gi; });
  return d->scale * f;
}

// The factor of method `fast`: 1 / |cost| at the warm start. SLSQP's quasi-Newton model starts
// from the identity, so its first steps are the gradient's size; the closed loop keeps the
// tracker near the target, where the cost is ~1e-8 m^2 s and those steps are ~1e-7 of the box:
// the raw problem spends ~130 evaluations growing them. Scaling moves no minimiser.
double cost_scale(const ObservabilityMpcParams& p, const Feedback& fb, double dt, const std::vector<double>& x) {
  const double f = std::abs(observability_mpc_cost(p, fb, dt, x, nullptr));
  return f > 1e-300 && std::isfinite(f) ? 1.0 / f : 1.0;
}

// Method fast's probe from the mirrored warm start: its evaluations, and how much above the
// first solve's cost it may be after them to be continued (relative to that cost's magnitude).
// Measured (docs/results/observability-mpc.md): 10 and 1 end no worse than the reference on all
// 7,506 samples of seeds 1-3; 5 evaluations, or a margin of 0 (continue only if already lower),
// miss one to four of them.
constexpr int kMirrorProbeEvaluations = 10;
constexpr double kMirrorProbeMargin = 1.0;

// Speed rows for predicted steps 2..N (step 1 is in the box): for j = 1..N-1,
// v0 + dt (u1_0 + ... + u1_{j}) within +-vmax, written as 2 (N - 1) constraints c(x) <= 0.
struct SpeedRows {
  double v0, dt, vmax;
};

void speed_rows(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* r = static_cast<const SpeedRows*>(data);
  if (grad) std::fill(grad, grad + m * n, 0.0);
  double v = r->v0;
  for (unsigned j = 0; 2 * j < m; ++j) {
    v += r->dt * x[2 * j];  // speed after step j (j = 0 is bounded by the box; rows start at j = 1)
    const double vj = v + r->dt * x[2 * (j + 1)];
    result[2 * j] = vj - r->vmax;
    result[2 * j + 1] = -vj - r->vmax;
    if (grad) {
      for (unsigned i = 0; i <= j + 1; ++i) {
        grad[(2 * j) * n + 2 * i] = r->dt;
        grad[(2 * j + 1) * n + 2 * i] = -r->dt;
      }
    }
  }
}

template <class AD>
double cost_and_gradient(const ObservabilityMpcParams& p, const Feedback& fb, double dt, const std::vector<double>& z,
                         std::vector<double>& gradient) {
  const Eigen::Index n = static_cast<Eigen::Index>(z.size());
  std::vector<AD> za(z.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    za[static_cast<std::size_t>(i)].value() = z[static_cast<std::size_t>(i)];
    za[static_cast<std::size_t>(i)].derivatives().setZero(n);
    za[static_cast<std::size_t>(i)].derivatives()[i] = 1.0;
  }
  const AD c = horizon_cost<AD>(p, fb, dt, za);
  gradient.assign(c.derivatives().data(), c.derivatives().data() + n);
  return c.value();
}

}  // namespace

double observability_mpc_cost(const ObservabilityMpcParams& p, const Feedback& fb, double dt,
                              const std::vector<double>& z, std::vector<double>* gradient) {
  if (!gradient) return horizon_cost<double>(p, fb, dt, z);
  if (z.size() <= 20) return cost_and_gradient<SmallAD>(p, fb, dt, z, *gradient);
  return cost_and_gradient<LargeAD>(p, fb, dt, z, *gradient);
}

Eigen::VectorXd UnicycleObservabilityMpc::command(const Feedback& fb, const InputBox& box) {
  const int N = params_.horizon;
  const std::size_t n = static_cast<std::size_t>(2 * N);
  std::vector<double> lower(n), upper(n);
  for (int j = 0; j < N; ++j) {
    lower[2 * j] = -limits_.accel_max;
    upper[2 * j] = limits_.accel_max;
    lower[2 * j + 1] = -limits_.turn_rate_max;
    upper[2 * j + 1] = limits_.turn_rate_max;
  }
  // The first step's box carries the speed rows of the current sample.
  lower[0] = box.lower[0];
  upper[0] = box.upper[0];
  lower[1] = box.lower[1];
  upper[1] = box.upper[1];

  // Warm start: the previous plan shifted by one step, its last input repeated; or the plan a
  // caller supplied (warm_start).
  std::vector<double> x(n, 0.0);
  if (warm_start_.size() == n) {
    x = warm_start_;
    warm_start_.clear();
  } else if (plan_.size() == n) {
    std::copy(plan_.begin() + 2, plan_.end(), x.begin());
    x[n - 2] = plan_[n - 2];
    x[n - 1] = plan_[n - 1];
  }
  for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);

  SpeedRows rows{fb.state[3], dt_, limits_.speed_max};
  // One SLSQP solve from xs of scale * cost with at most `evaluations` evaluations.
  auto solve = [&](std::vector<double>& xs, double scale, int evaluations) {
    SolverData data{&params_, &fb, dt_, scale};
    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(objective, &data);
    if (N > 1) opt.add_inequality_mconstraint(speed_rows, &rows, std::vector<double>(static_cast<std::size_t>(2 * (N - 1)), 1e-9));
    opt.set_xtol_rel(params_.tolerance);
    opt.set_maxeval(evaluations);
    return solve_keeping_admissible(opt, xs, lower, upper);
  };
  if (params_.method != ObservabilityMpcMethod::fast) {
    report_ = solve(x, 1.0, params_.max_evaluations);
  } else {
    // Method fast. The solve of the scaled cost from the warm start, as the reference's but with
    // steps of the box's scale from the first (cost_scale)...
    const std::vector<double> start = x;
    report_ = solve(x, cost_scale(params_, fb, dt_, x), params_.max_evaluations);
    // ...then a short probe from the mirrored warm start (every turn rate negated). Near the
    // target the horizon problem is nearly symmetric about the tracker's heading (turning round
    // the target left or right), and its minima come in near-mirror pairs of close cost; the
    // scaled solve's long first steps can end in the other one than the reference's short steps
    // would from the same history. The probe is continued to convergence only if after
    // kMirrorProbeEvaluations its cost is within kMirrorProbeMargin of the first solve's
    // (docs/results/observability-mpc.md, measured over 8 seeds); the lower end point is kept.
    int budget = params_.max_evaluations - report_.evaluations;
    if (budget > 0) {
      std::vector<double> y = start;
      for (std::size_t i = 1; i < n; i += 2) y[i] = std::clamp(-y[i], lower[i], upper[i]);
      SolverReport probe = solve(y, cost_scale(params_, fb, dt_, y), std::min(budget, kMirrorProbeEvaluations));
      budget -= probe.evaluations;
      const double first = observability_mpc_cost(params_, fb, dt_, x, nullptr);
      double probe_cost = observability_mpc_cost(params_, fb, dt_, y, nullptr);
      if (probe.status == SolverStatus::max_evaluations && budget > 0 &&
          probe_cost <= first + kMirrorProbeMargin * std::abs(first)) {
        const SolverReport rest = solve(y, cost_scale(params_, fb, dt_, y), budget);
        probe.status = rest.status;
        probe.evaluations += rest.evaluations;
        probe_cost = observability_mpc_cost(params_, fb, dt_, y, nullptr);
      }
      const int evaluations = report_.evaluations + probe.evaluations;
      if (probe_cost < first) {
        x = y;
        report_ = probe;
      }
      report_.evaluations = evaluations;
    }
  }
  plan_ = x;
  return Eigen::Vector2d(x[0], x[1]);
}

}  // namespace obs_track
