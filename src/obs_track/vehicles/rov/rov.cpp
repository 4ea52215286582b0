#include "obs_track/vehicles/rov/rov.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/math/gauss_legendre.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/rov/rov_backup.hpp"

namespace obs_track {

namespace {

using Meas = RovMeasurementIndex;
using Fb = RovFeedbackIndex;

// The true ROV: every velocity follows its held command with its time constant. Starting inside
// the command box, each velocity stays inside it (a convex combination of the start and the
// command), so the plant needs no bound of its own and no event.
class RovPlant final : public Plant {
 public:
  explicit RovPlant(const RovParams& p)
      : inv_tu_(1.0 / p.surge_time_constant),
        inv_tv_(1.0 / p.sway_time_constant),
        inv_tw_(1.0 / p.heave_time_constant),
        inv_tr_(1.0 / p.yaw_rate_time_constant) {}

  int size() const override { return 8; }
  void hold(const Eigen::VectorXd& u) override { u_ = u.head<4>(); }

  void rhs(double, const double* x, double* xdot) const override {
    const double c = std::cos(x[3]), s = std::sin(x[3]);
    xdot[0] = x[4] * c - x[5] * s;
    xdot[1] = x[4] * s + x[5] * c;
    xdot[2] = x[6];
    xdot[3] = x[7];
    xdot[4] = (u_[0] - x[4]) * inv_tu_;
    xdot[5] = (u_[1] - x[5]) * inv_tv_;
    xdot[6] = (u_[2] - x[6]) * inv_tw_;
    xdot[7] = (u_[3] - x[7]) * inv_tr_;
  }

 private:
  double inv_tu_, inv_tv_, inv_tw_, inv_tr_;
  Eigen::Vector4d u_ = Eigen::Vector4d::Zero();
};

// Of a box row whose bounds crossed (a noisy depth far above the surface): the bound that
// pushes back toward the limit as hard as allowed.
void uncross(double& lo, double& hi, double toward) {
  if (lo > hi) lo = hi = toward;
}

Eigen::Matrix2d rotation(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

}  // namespace

double rov_decay(double h, double time_constant) { return std::exp(-h / time_constant); }

double rov_decay_integral(double h, double time_constant) { return -time_constant * std::expm1(-h / time_constant); }

double rov_heading_at(double s, double psi0, double r0, double r_cmd, double yaw_time_constant) {
  return psi0 + r_cmd * s + (r0 - r_cmd) * rov_decay_integral(s, yaw_time_constant);
}

RovHorizontalMaps rov_horizontal_maps(const RovParams& p, double psi0, double r0, double r_cmd, double h) {
  RovHorizontalMaps m{Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero()};
  constexpr int pieces = 4;
  const double piece = h / pieces;
  for (int k = 0; k < pieces; ++k) {
    const double a = k * piece, b = (k + 1) * piece;
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int i = 0; i < 4; ++i) {
      const double s = mid + half * GaussLegendre4::nodes[static_cast<std::size_t>(i)];
      const double wgt = half * GaussLegendre4::weights[static_cast<std::size_t>(i)];
      const Eigen::Matrix2d R = rotation(rov_heading_at(s, psi0, r0, r_cmd, p.yaw_rate_time_constant));
      const double eu = rov_decay(s, p.surge_time_constant), ev = rov_decay(s, p.sway_time_constant);
      m.from_velocity.col(0) += wgt * eu * R.col(0);
      m.from_velocity.col(1) += wgt * ev * R.col(1);
      m.from_command.col(0) += wgt * (1.0 - eu) * R.col(0);
      m.from_command.col(1) += wgt * (1.0 - ev) * R.col(1);
    }
  }
  return m;
}

Eigen::Matrix<double, 8, 1> rov_step(const RovParams& p, const Eigen::Matrix<double, 8, 1>& x, const Eigen::Vector4d& u,
                                     double h) {
  const RovHorizontalMaps maps = rov_horizontal_maps(p, x[3], x[7], u[3], h);
  Eigen::Matrix<double, 8, 1> out;
  out.head<2>() = x.head<2>() + maps.from_velocity * x.segment<2>(4) + maps.from_command * u.head<2>();
  out[2] = x[2] + u[2] * h + (x[6] - u[2]) * rov_decay_integral(h, p.heave_time_constant);
  out[3] = rov_heading_at(h, x[3], x[7], u[3], p.yaw_rate_time_constant);
  const double tau[4] = {p.surge_time_constant, p.sway_time_constant, p.heave_time_constant, p.yaw_rate_time_constant};
  for (int i = 0; i < 4; ++i) out[4 + i] = u[i] + (x[4 + i] - u[i]) * rov_decay(h, tau[i]);
  return out;
}

double rov_surface_bound(const RovParams& p, double z, double w0, double h) {
  const double carried = rov_decay_integral(h, p.heave_time_constant);  // w0's share of the displacement
  return -(z + w0 * carried) / (h - carried);
}

std::unique_ptr<Plant> Rov::make_plant() const { return std::make_unique<RovPlant>(params_); }

Eigen::VectorXd Rov::measure(const Eigen::VectorXd& x, const TargetState& target) const {
  const Eigen::Vector3d rel(x[0] - target.position.x(), x[1] - target.position.y(), x[2] - target.depth);
  Eigen::VectorXd y(Meas::size);
  y << rel.norm(), x[2], x[3], x[7], x[4], x[5], x[6];
  return y;
}

RelativeKinematics Rov::relative(const Eigen::VectorXd& x, const TargetState& target) const {
  return {x.head<2>() - target.position, rotation(x[3]) * x.segment<2>(4) - target.velocity};
}

Eigen::VectorXd Rov::feedback_state(const Eigen::Vector2d& relative_position, const Eigen::VectorXd& y) const {
  Eigen::VectorXd s(Fb::size);
  s << relative_position.x(), relative_position.y(), y[Meas::psi], y[Meas::u], y[Meas::v], y[Meas::w], y[Meas::r],
      y[Meas::depth];
  return s;
}

InputBox Rov::input_box(const Feedback& fb, double dt) const {
  const RovParams& p = params_;
  double w_lo = std::max(-p.heave_max, rov_surface_bound(p, fb.state[Fb::z], fb.state[Fb::w], dt));
  double w_hi = p.heave_max;
  uncross(w_lo, w_hi, p.heave_max);
  InputBox box;
  box.lower = Eigen::Vector4d(-p.surge_max, -p.sway_max, w_lo, -p.yaw_rate_max);
  box.upper = Eigen::Vector4d(p.surge_max, p.sway_max, w_hi, p.yaw_rate_max);
  return box;
}

double Rov::full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                                 const Eigen::VectorXd&) const {
  const RelativeKinematics rel = relative(x, target);
  const Eigen::Vector2d line_in_body = rotation(x[3]).transpose() * rel.position;
  Eigen::MatrixXd O = Eigen::MatrixXd::Zero(4, 4);
  O.row(0) << rel.position.x(), rel.position.y(), 0.0, 0.0;
  O.row(1) << rel.velocity.x(), rel.velocity.y(), line_in_body.x(), line_in_body.y();
  O(2, 2) = 1.0;
  O(3, 3) = 1.0;
  return inverse_condition_number(O);
}

RelativeMotion Rov::relative_motion(const Feedback& fb) const {
  const RovParams& p = params_;
  const Eigen::VectorXd& s = fb.state;
  const Eigen::Matrix2d R = rotation(s[Fb::psi]);
  const double u = s[Fb::u], v = s[Fb::v], w = s[Fb::w], r = s[Fb::r];
  RelativeMotion m;
  m.position = Eigen::Vector3d(s[Fb::x_r], s[Fb::y_r], s[Fb::z] - fb.target.depth);
  const Eigen::Vector2d velocity = R * Eigen::Vector2d(u, v) - fb.target.velocity;
  m.velocity = Eigen::Vector3d(velocity.x(), velocity.y(), w);
  const Eigen::Vector2d body_accel(-u / p.surge_time_constant - r * v, -v / p.sway_time_constant + r * u);
  const Eigen::Vector2d accel = R * body_accel - fb.target.acceleration;
  m.acceleration = Eigen::Vector3d(accel.x(), accel.y(), -w / p.heave_time_constant);
  m.acceleration_gain = Eigen::MatrixXd::Zero(3, 4);
  m.acceleration_gain.block<2, 1>(0, 0) = R.col(0) / p.surge_time_constant;
  m.acceleration_gain.block<2, 1>(0, 1) = R.col(1) / p.sway_time_constant;
  m.acceleration_gain(2, 2) = 1.0 / p.heave_time_constant;
  return m;
}

std::optional<double> Rov::braking_deceleration(const Feedback&) const {
  const RovParams& p = params_;
  return std::min({p.surge_max / p.surge_time_constant, p.sway_max / p.sway_time_constant,
                   p.heave_max / p.heave_time_constant});
}

std::unique_ptr<BackupModel> Rov::backup_model(const Feedback& feedback, BackupLaw law) const {
  return rov_backup_model(params_, feedback, law);
}

}  // namespace obs_track
