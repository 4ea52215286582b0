#include "obs_track/control/barriers/backup_set_barrier.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

BackupSetBarrier::BackupSetBarrier(const BackupSetSettings& settings, BarrierSoftness softness)
    : Barrier(softness), s_(settings), steps_(std::max(1, static_cast<int>(std::lround(settings.horizon / settings.step)))) {}

void BackupSetBarrier::ranges(const BackupModel& model, const Eigen::VectorXd& x0, const Eigen::Vector3d& v_ta,
                              const Eigen::Vector3d& a_ta, std::vector<double>& out) const {
  const double h = s_.step;
  const Eigen::Index n = x0.size();
  Eigen::VectorXd x = x0, y(n), k1(n), k2(n), k3(n), k4(n), u;
  out.resize(static_cast<std::size_t>(steps_) + 2);
  auto relative = [&](double t) -> Eigen::Vector3d { return x.head<3>() - (t * v_ta + 0.5 * t * t * a_ta); };
  for (int k = 0; k < steps_; ++k) {
    const double t = k * h;
    const Eigen::Vector3d p = relative(t);
    out[static_cast<std::size_t>(k)] = p.norm();
    model.backup_input(x, p, v_ta + t * a_ta, h, u);
    // One RK4 step with the backup input held (the model is target-free: the target moves only
    // in `relative`).
    model.derivative(x, u, k1);
    y = x + 0.5 * h * k1;
    model.derivative(y, u, k2);
    y = x + 0.5 * h * k2;
    model.derivative(y, u, k3);
    y = x + h * k3;
    model.derivative(y, u, k4);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const double T = steps_ * h;
  const Eigen::Vector3d p = relative(T);
  out[static_cast<std::size_t>(steps_)] = p.norm();
  // The terminal set: the relative velocity at the horizon held, a straight line whose least
  // range is |p| when it opens (p . w >= 0), its closest approach otherwise.
  model.backup_input(x, p, v_ta + T * a_ta, h, u);
  model.derivative(x, u, k1);
  const Eigen::Vector3d w = k1.head<3>() - (v_ta + T * a_ta);
  const double pw = p.dot(w), ww = w.squaredNorm();
  out.back() = pw < 0.0 && ww > 0.0 ? std::sqrt(std::max(0.0, p.squaredNorm() - pw * pw / ww)) : p.norm();
}

BarrierCondition BackupSetBarrier::condition(const BarrierContext& ctx) const {
  const std::unique_ptr<BackupModel> model = ctx.vehicle.backup_model(ctx.feedback, s_.law);
  if (!model)
    throw std::runtime_error(std::string("barrier backup_set: vehicle ") + ctx.vehicle.name() +
                             " has no backup model");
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

}  // namespace obs_track
