#include "obs_track/control/barriers/backup_set_barrier.hpp"
#include "obs_track/control/barriers/backup_set_barrier_part.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "obs_track/control/barriers/min_range_barrier.hpp"

namespace obs_track {

namespace {

// The perturbation of a central difference: 1e-6 in the direction's largest component (state
// numbers are metres, m/s, rad and rotation entries, all of order 1 in these vehicles); the
// error is then the rollout's rounding over 2e-6, far below the contract test's 1e-4.
constexpr double kDifference = 1e-6;

// The least range near node j: at an interior node the vertex of the parabola through its
// neighbours (the rollout's closest approach between nodes, so that h_b follows the continuous
// minimum rather than the node that happens to be nearest it, and moves smoothly as the nodes
// slide along the path from sample to sample); at node 0, the last node and the tail the value
// itself.
double least_near(const std::vector<double>& r, std::size_t j) {
  if (j == 0 || j + 2 >= r.size()) return r[j];
  const double a = r[j - 1], b = r[j], c = r[j + 1];
  const double curvature = a - 2.0 * b + c;
  if (!(curvature > 0.0)) return b;
  return b - (c - a) * (c - a) / (8.0 * curvature);
}

// The vehicle's backup model at the feedback; a vehicle without one cannot carry the barrier.
std::unique_ptr<BackupModel> backup_model_of(const BarrierContext& ctx, BackupLaw law) {
  std::unique_ptr<BackupModel> model = ctx.vehicle.backup_model(ctx.feedback, law);
  if (!model)
    throw std::runtime_error(std::string("barrier backup_set: vehicle ") + ctx.vehicle.name() +
                             " has no backup model");
  return model;
}

// Scratch of the rollouts' RK4 steps, of the model's state size.
struct RolloutScratch {
  explicit RolloutScratch(Eigen::Index n) : y(n), k1(n), k2(n), k3(n), k4(n) {}
  Eigen::VectorXd y, k1, k2, k3, k4;
};

// One RK4 step of h with the input u held (the model is target-free: the target moves only in
// the relative position the callers form).
void rk4_step_held(const BackupModel& model, const Eigen::VectorXd& u, double h, Eigen::VectorXd& x, RolloutScratch& w) {
  model.derivative(x, u, w.k1);
  w.y = x + 0.5 * h * w.k1;
  model.derivative(w.y, u, w.k2);
  w.y = x + 0.5 * h * w.k2;
  model.derivative(w.y, u, w.k3);
  w.y = x + h * w.k3;
  model.derivative(w.y, u, w.k4);
  x += h / 6.0 * (w.k1 + 2.0 * w.k2 + 2.0 * w.k3 + w.k4);
}

// The terminal set at the horizon: the relative velocity there (the law's input at x, relative
// position p, target velocity v_target) held, a straight line whose least range is |p| when it
// opens (p . w >= 0), its closest approach otherwise.
double terminal_least_range(const BackupModel& model, const Eigen::VectorXd& x, const Eigen::Vector3d& p,
                            const Eigen::Vector3d& v_target, double law_dt, Eigen::VectorXd& u, RolloutScratch& w) {
  model.backup_input(x, p, v_target, law_dt, u);
  model.derivative(x, u, w.k1);
  const Eigen::Vector3d rel = w.k1.head<3>() - v_target;
  const double pw = p.dot(rel), ww = rel.squaredNorm();
  return pw < 0.0 && ww > 0.0 ? std::sqrt(std::max(0.0, p.squaredNorm() - pw * pw / ww)) : p.norm();
}

}  // namespace

BackupSetBarrier::BackupSetBarrier(const BackupSetSettings& settings, BarrierSoftness softness)
    : Barrier(softness),
      s_(settings),
      steps_(std::max(1, static_cast<int>(std::lround(settings.horizon / settings.step)))),
      hold_(std::max(1, static_cast<int>(std::lround(settings.sample / settings.step)))) {}

// The sampled condition's rollouts from one feedback (the header, "Sampled"): the law held over
// each sample, the first sample's input optionally given; the target's acceleration held up to
// the horizon from now (`until`) and its velocity after.
struct BackupSetBarrier::Sampled {
  const BackupSetBarrier& barrier;
  std::unique_ptr<BackupModel> model;
  Eigen::VectorXd x0;
  Eigen::Vector3d v_ta, a_ta;
  double until = 0.0, reach = 0.0;
  double g_now = 0.0;    // least - reach of the rollout now
  double g_ref = 0.0;     // the least g after the sample the condition accepts (the header)
  double least_now = 0.0;
  double dt = 0.0, rate = 0.0;  // the hold's length and gain' = min(gain, 1 / dt)

  Sampled(const BackupSetBarrier& b, const BarrierContext& ctx) : barrier(b) {
    model = backup_model_of(ctx, b.s_.law);
    const TargetState& target = ctx.feedback.target;
    v_ta = Eigen::Vector3d(target.velocity.x(), target.velocity.y(), 0.0);
    a_ta = Eigen::Vector3d(target.acceleration.x(), target.acceleration.y(), 0.0);
    x0 = model->initial_state();
    until = b.steps_ * b.s_.step;
    reach = safety_reach(b.s_.distance, b.s_.buffer, b.s_.estimate_sigmas, ctx.feedback.covariance);
    dt = b.hold_ * b.s_.step;
    rate = std::min(b.s_.gain, 1.0 / dt);
    std::vector<double> r;
    ranges(nullptr, b.steps_, r);
    const std::size_t j = static_cast<std::size_t>(std::min_element(r.begin(), r.end()) - r.begin());
    least_now = least_near(r, j);
    g_now = least_now - reach;
    g_ref = (1.0 - rate * dt) * g_now;
  }
  Eigen::Vector3d target_position(double t) const {
    const double s = std::min(t, until);
    return s * v_ta + 0.5 * s * s * a_ta + (t - s) * (v_ta + s * a_ta);
  }
  Eigen::Vector3d target_velocity(double t) const { return v_ta + std::min(t, until) * a_ta; }

  // Ranges at the nodes 0..steps and (last) the straight-line tail, `first` held over the first
  // sample (the law's input when null).
  void ranges(const Eigen::VectorXd* first, int steps, std::vector<double>& out) const {
    const double h = barrier.s_.step;
    Eigen::VectorXd x = x0, u;
    RolloutScratch w(x0.size());
    out.resize(static_cast<std::size_t>(steps) + 2);
    for (int k = 0; k < steps; ++k) {
      const double t = k * h;
      const Eigen::Vector3d p = x.head<3>() - target_position(t);
      out[static_cast<std::size_t>(k)] = p.norm();
      if (k % barrier.hold_ == 0) {
        if (k == 0 && first) u = *first;
        else model->backup_input(x, p, target_velocity(t), dt, u);
      }
      rk4_step_held(*model, u, h, x, w);
    }
    const double T = steps * h;
    const Eigen::Vector3d p = x.head<3>() - target_position(T);
    out[static_cast<std::size_t>(steps)] = p.norm();
    out.back() = terminal_least_range(*model, x, p, target_velocity(T), dt, u, w);
  }
  // The least range after now (node 0 excluded; it is a neighbour of node 1's parabola) of the
  // rollout holding u for the first sample, and its node.
  double next(const Eigen::VectorXd& u, std::vector<double>& r, std::size_t& j) const {
    ranges(&u, barrier.steps_ + barrier.hold_, r);
    j = static_cast<std::size_t>(std::min_element(r.begin() + 1, r.end()) - r.begin());
    return least_after_now(r, j);
  }
  // least_near at a node after now: node 1 is a least node of the whole path only where the
  // range does not rise from node 0 to it; where it does, the parabola's vertex lies before node
  // 1 (now or in the past), so the least range after now is node 1's own.
  static double least_after_now(const std::vector<double>& r, std::size_t j) {
    return j == 1 && r[0] < r[1] ? r[1] : least_near(r, j);
  }
  double lhs(double least_next) const { return (least_next - reach - g_ref) / dt; }
  Eigen::VectorXd backup_input() const {
    Eigen::VectorXd u;
    model->backup_input(x0, x0.head<3>(), v_ta, dt, u);
    return u;
  }
};

double BackupSetBarrier::value(const BarrierContext& ctx) const {
  if (s_.condition == BackupCondition::sampled) return Sampled(*this, ctx).least_now - s_.distance;
  const std::unique_ptr<BackupModel> model = backup_model_of(ctx, s_.law);
  const TargetState& target = ctx.feedback.target;
  std::vector<double> r;
  ranges(*model, model->initial_state(), Eigen::Vector3d(target.velocity.x(), target.velocity.y(), 0.0),
         Eigen::Vector3d(target.acceleration.x(), target.acceleration.y(), 0.0), r);
  const std::size_t j = static_cast<std::size_t>(std::min_element(r.begin(), r.end()) - r.begin());
  return least_near(r, j) - s_.distance;
}

BarrierCondition BackupSetBarrier::sampled_condition(const BarrierContext& ctx, const Eigen::VectorXd* about) const {
  const Sampled z(*this, ctx);
  const Eigen::Index nu = z.model->inputs();
  const Eigen::VectorXd u0 = about ? *about : z.backup_input();
  std::vector<double> r;
  std::size_t j = 0;
  const double c0 = z.lhs(z.next(u0, r, j));
  BarrierCondition c;
  c.value = z.least_now - s_.distance;
  c.gain.resize(nu);
  // Central differences of the composed rollout along each input, at the least node of u0's
  // (the branch of the minimum the linearisation follows), 1e-3 of the input's box size.
  Eigen::VectorXd u = u0;
  for (Eigen::Index i = 0; i < nu; ++i) {
    double size = 1.0;
    if (ctx.box) size = std::max(std::abs(ctx.box->lower[i]), std::abs(ctx.box->upper[i]));
    const double e = 1e-3 * (size > 0.0 ? size : 1.0);
    u[i] = u0[i] + e;
    z.ranges(&u, steps_ + hold_, r);
    const double plus = Sampled::least_after_now(r, j);
    u[i] = u0[i] - e;
    z.ranges(&u, steps_ + hold_, r);
    const double minus = Sampled::least_after_now(r, j);
    u[i] = u0[i];
    c.gain[i] = (plus - minus) / (2.0 * e * z.dt);
  }
  // The row aims kSampledTolerance inside the exact condition: its solution, on the row's
  // boundary, then meets the exact one wherever the curvature in u costs less than that.
  c.drift = c0 - kSampledTolerance - c.gain.dot(u0);
  return c;
}

ExactCheck BackupSetBarrier::exact(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  const Sampled z(*this, ctx);
  std::vector<double> r;
  std::size_t j = 0;
  const double c = z.lhs(z.next(u, r, j));
  return {c, c >= -kSampledTolerance};
}

BarrierCondition BackupSetBarrier::condition_about(const BarrierContext& ctx, const Eigen::VectorXd& u) const {
  if (s_.condition != BackupCondition::sampled) return condition(ctx);
  return sampled_condition(ctx, &u);
}

Eigen::VectorXd BackupSetBarrier::fallback_input(const BarrierContext& ctx) const {
  Eigen::VectorXd u = Sampled(*this, ctx).backup_input();
  if (ctx.box) u = u.cwiseMax(ctx.box->lower).cwiseMin(ctx.box->upper);
  return u;
}

void BackupSetBarrier::ranges(const BackupModel& model, const Eigen::VectorXd& x0, const Eigen::Vector3d& v_ta,
                              const Eigen::Vector3d& a_ta, std::vector<double>& out) const {
  const double h = s_.step;
  Eigen::VectorXd x = x0, u;
  RolloutScratch w(x0.size());
  out.resize(static_cast<std::size_t>(steps_) + 2);
  auto relative = [&](double t) -> Eigen::Vector3d { return x.head<3>() - (t * v_ta + 0.5 * t * t * a_ta); };
  for (int k = 0; k < steps_; ++k) {
    const double t = k * h;
    const Eigen::Vector3d p = relative(t);
    out[static_cast<std::size_t>(k)] = p.norm();
    model.backup_input(x, p, v_ta + t * a_ta, h, u);
    rk4_step_held(model, u, h, x, w);
  }
  const double T = steps_ * h;
  const Eigen::Vector3d p = relative(T);
  out[static_cast<std::size_t>(steps_)] = p.norm();
  out.back() = terminal_least_range(model, x, p, v_ta + T * a_ta, h, u, w);
}

BarrierCondition BackupSetBarrier::condition(const BarrierContext& ctx) const {
  if (s_.condition == BackupCondition::sampled) return sampled_condition(ctx, ctx.input);
  const std::unique_ptr<BackupModel> model = backup_model_of(ctx, s_.law);
  const double reach = safety_reach(s_.distance, s_.buffer, s_.estimate_sigmas, ctx.feedback.covariance);
  const TargetState& target = ctx.feedback.target;
  const Eigen::Vector3d v_ta(target.velocity.x(), target.velocity.y(), 0.0);
  const Eigen::Vector3d a_ta(target.acceleration.x(), target.acceleration.y(), 0.0);
  const Eigen::VectorXd x0 = model->initial_state();
  const Eigen::Index nu = model->inputs();

  std::vector<double> r;
  ranges(*model, x0, v_ta, a_ta, r);
  const std::size_t j = static_cast<std::size_t>(std::min_element(r.begin(), r.end()) - r.begin());
  const double least = least_near(r, j);

  // The derivative of the minimising node's range along (dx, dv): central differences of two
  // rollouts.
  std::vector<double> plus, minus;
  auto along = [&](const Eigen::VectorXd& dx, const Eigen::Vector3d& dv) {
    const double size = std::max(dx.cwiseAbs().maxCoeff(), dv.cwiseAbs().maxCoeff());
    if (!(size > 0.0)) return 0.0;
    const double e = kDifference / size;
    ranges(*model, x0 + e * dx, v_ta + e * dv, a_ta, plus);
    ranges(*model, x0 - e * dx, v_ta - e * dv, a_ta, minus);
    return (least_near(plus, j) - least_near(minus, j)) / (2.0 * e);
  };

  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu), f0, fp, fm;
  model->derivative(x0, u, f0);
  const std::vector<Eigen::Index> curved = model->curved_inputs();
  BarrierCondition c;
  c.value = least - s_.distance;
  // The drift: the model's motion at u = 0 relative to the moving target, and the target's
  // velocity changing by its acceleration.
  Eigen::VectorXd drift_direction = f0;
  drift_direction.head<3>() -= v_ta;
  c.drift = along(drift_direction, a_ta) + s_.gain * (least - reach);
  c.gain.resize(nu);
  if (!curved.empty()) c.curvature = Eigen::MatrixXd::Zero(nu, nu);
  for (Eigen::Index i = 0; i < nu; ++i) {
    u.setZero();
    u[i] = 1.0;
    model->derivative(x0, u, fp);
    const bool quadratic = std::find(curved.begin(), curved.end(), i) != curved.end();
    if (!quadratic) {
      c.gain[i] = along(fp - f0, Eigen::Vector3d::Zero());
      continue;
    }
    u[i] = -1.0;
    model->derivative(x0, u, fm);
    c.gain[i] = along(0.5 * (fp - fm), Eigen::Vector3d::Zero());
    c.curvature(i, i) = along(fp + fm - 2.0 * f0, Eigen::Vector3d::Zero());
  }
  return c;
}

std::unique_ptr<Barrier> BackupSetBarrierPart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<BackupSetBarrier>(
      BackupSetSettings{p.distance, p.buffer, p.estimate_sigmas, p.gain, p.horizon, p.step, p.law, p.condition, c.dt},
      softness_of(p));
}

// The spelling of the key's values in scenario files.
const char* to_string(BackupCondition condition) {
  switch (condition) {
    case BackupCondition::continuous: return "continuous";
    case BackupCondition::sampled: return "sampled";
  }
  return "?";
}

}  // namespace obs_track
