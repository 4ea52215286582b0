#include "obs_track/vehicles/glider/glider_observability_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "obs_track/control/slsqp_solve.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"

namespace obs_track {

namespace {

using Index = GliderFeedbackIndex;
using StateVector = Eigen::Matrix<double, kGliderStateSize, 1>;

// The horizon problem at one sample: the start state (position relative to the target), the
// held buoyancy and mass, and the target's velocity.
struct Horizon {
  const GliderParams* model;
  const ObservabilityMpcParams* params;
  double dt;
  int substeps;
  double m0, rp1;
  Eigen::Vector2d target_velocity;
  StateVector start;
};

// The relative motion: the model's derivative with the target's velocity taken off b'.
void relative_derivative(const Horizon& h, const StateVector& x, double delta, StateVector& xdot) {
  glider_derivative(*h.model, x.data(), GliderInput{h.m0, h.rp1, delta}, xdot.data());
  xdot[0] -= h.target_velocity.x();
  xdot[1] -= h.target_velocity.y();
}

// One sample of dt under a held tail angle, by RK4.
StateVector advance(const Horizon& h, StateVector x, double delta) {
  const double step = h.dt / h.substeps;
  StateVector k1, k2, k3, k4;
  for (int i = 0; i < h.substeps; ++i) {
    relative_derivative(h, x, delta, k1);
    relative_derivative(h, x + 0.5 * step * k1, delta, k2);
    relative_derivative(h, x + 0.5 * step * k2, delta, k3);
    relative_derivative(h, x + step * k3, delta, k4);
    x += (step / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// dt (beta ||tau_e||^2 + (1 - beta) O) at a predicted state.
double stage_cost(const Horizon& h, const StateVector& x) {
  const GliderState s = unpack_glider_state(x.data());
  const Eigen::Vector2d rel = s.position.head<2>();
  const Eigen::Vector2d vrel = (s.rotation * s.velocity).head<2>() - h.target_velocity;
  double metric = 0.0;
  if (h.params->metric == ObservabilityMetric::barrier) {
    const double D = rel.x() * vrel.y() - rel.y() * vrel.x();
    metric = -D * D;
  } else {
    metric = -inverse_condition_number_2x2(rel.x(), rel.y(), vrel.x(), vrel.y());
  }
  return h.dt * (h.params->beta * rel.squaredNorm() + (1.0 - h.params->beta) * metric);
}

// Cost of steps from..N-1 starting at state x (the state after `from` samples).
double tail_cost(const Horizon& h, StateVector x, const std::vector<double>& deltas, std::size_t from) {
  double cost = 0.0;
  for (std::size_t j = from; j < deltas.size(); ++j) {
    x = advance(h, x, deltas[j]);
    cost += stage_cost(h, x);
  }
  return cost;
}

double horizon_cost(const Horizon& h, const std::vector<double>& deltas, std::vector<double>* gradient) {
  const std::size_t n = deltas.size();
  // The nominal trajectory, keeping the state at every sample and the running cost.
  std::vector<StateVector> states(n + 1);
  std::vector<double> prefix(n + 1, 0.0);
  states[0] = h.start;
  for (std::size_t j = 0; j < n; ++j) {
    states[j + 1] = advance(h, states[j], deltas[j]);
    prefix[j + 1] = prefix[j] + stage_cost(h, states[j + 1]);
  }
  if (gradient) {
    // delta_k changes samples k+1..N only: re-simulate from the state at sample k.
    constexpr double kStep = 1e-6;
    gradient->assign(n, 0.0);
    std::vector<double> perturbed = deltas;
    if (h.params->method == ObservabilityMpcMethod::fast) {
      // Method fast: forward differences from the nominal tail (its cost is prefix[n] - prefix[k]),
      // one re-simulation per tail angle instead of two. The step 1e-7 rad gave the lowest costs
      // of 1e-8 and 1e-7 (docs/results/observability-mpc.md).
      constexpr double step = 1e-7;
      for (std::size_t k = 0; k < n; ++k) {
        perturbed[k] = deltas[k] + step;
        const double up = tail_cost(h, states[k], perturbed, k);
        perturbed[k] = deltas[k];
        (*gradient)[k] = (up - (prefix[n] - prefix[k])) / step;
      }
      return prefix[n];
    }
    for (std::size_t k = 0; k < n; ++k) {
      perturbed[k] = deltas[k] + kStep;
      const double up = tail_cost(h, states[k], perturbed, k);
      perturbed[k] = deltas[k] - kStep;
      const double down = tail_cost(h, states[k], perturbed, k);
      perturbed[k] = deltas[k];
      (*gradient)[k] = (up - down) / (2.0 * kStep);
    }
  }
  return prefix[n];
}

Horizon make_horizon(const GliderParams& model, const ObservabilityMpcParams& params, const Feedback& fb, double dt,
                     double m0, double rp1) {
  Horizon h{&model, &params, dt, std::max(1, static_cast<int>(std::ceil(dt / params.prediction_step - 1e-9))),
            m0, rp1, fb.target.velocity, StateVector::Zero()};
  const Eigen::VectorXd& s = fb.state;
  GliderState g;
  g.position = Eigen::Vector3d(s[Index::x_r], s[Index::y_r], s[Index::depth]);
  g.rotation = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  g.velocity = s.segment<3>(Index::v1);
  g.rate = s.segment<3>(Index::w1);
  pack_glider_state(g, h.start.data());
  return h;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  const auto* h = static_cast<const Horizon*>(data);
  const std::vector<double> deltas(x, x + n);
  std::vector<double> g;
  const double f = horizon_cost(*h, deltas, grad ? &g : nullptr);
  if (grad) std::copy(g.begin(), g.end(), grad);
  return f;
}

}  // namespace

double glider_observability_mpc_cost(const GliderParams& model, const ObservabilityMpcParams& params,
                                     const Feedback& feedback, double dt, double m0, double rp1,
                                     const std::vector<double>& deltas, std::vector<double>* gradient) {
  return horizon_cost(make_horizon(model, params, feedback, dt, m0, rp1), deltas, gradient);
}

GliderObservabilityMpc::GliderObservabilityMpc(const GliderParams& model, const BacksteppingParams& gains,
                                               const ObservabilityMpcParams& params, double dt, double initial_depth)
    : model_(model), params_(params), dt_(dt), vertical_(model, gains, dt, initial_depth) {}

Eigen::VectorXd GliderObservabilityMpc::command(const Feedback& fb, const InputBox& box) {
  // The backstepping advances its depth and pitch references; its m0 and r_p1 are held over
  // the horizon, its tail angle starts the first solve.
  const Eigen::VectorXd backstepping = vertical_.command(fb, box);
  const std::size_t n = static_cast<std::size_t>(params_.horizon);
  const double lo = box.lower[GliderInputIndex::delta], hi = box.upper[GliderInputIndex::delta];
  const std::vector<double> lower(n, lo), upper(n, hi);

  std::vector<double> x(n, backstepping[GliderInputIndex::delta]);
  if (plan_.size() == n) {
    std::copy(plan_.begin() + 1, plan_.end(), x.begin());
    x[n - 1] = plan_[n - 1];
  }
  for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);

  held_m0_ = backstepping[GliderInputIndex::m0];
  held_rp1_ = backstepping[GliderInputIndex::rp1];
  Horizon h = make_horizon(model_, params_, fb, dt_, held_m0_, held_rp1_);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(objective, &h);
  opt.set_xtol_rel(params_.tolerance);
  opt.set_maxeval(params_.max_evaluations);
  report_ = solve_keeping_admissible(opt, x, lower, upper);
  plan_ = x;

  const Eigen::Vector2d vertical = vertical_.depth_pitch_inputs(fb, box, x[0]);
  return Eigen::Vector3d(vertical[0], vertical[1], x[0]);
}

}  // namespace obs_track
