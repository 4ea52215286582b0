#include "obs_track/vehicles/speed_unicycle/speed_unicycle_ekf.hpp"

#include <cmath>
#include <numbers>

namespace obs_track {

namespace {

double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

template <std::size_t N>
Eigen::VectorXd squares(const std::array<double, N>& stds) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i) d[static_cast<Eigen::Index>(i)] = stds[i] * stds[i];
  return d;
}

}  // namespace

SpeedUnicycleEkf::SpeedUnicycleEkf(const SpeedUnicycleEkfParams& p, const Eigen::Vector3d& initial_mean) {
  belief_.mean = initial_mean;
  belief_.covariance = squares(p.initial_std).asDiagonal();
  Q_ = squares(p.process_std).asDiagonal();
  R_ = squares(p.measurement_std).asDiagonal();
}

void SpeedUnicycleEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  const Eigen::VectorXd& m = belief_.mean;
  const double range = std::sqrt(m[0] * m[0] + m[1] * m[1] + context.depth_difference * context.depth_difference);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, 3);
  if (range > 0.0) H.row(0) << m[0] / range, m[1] / range, 0.0;
  H(1, 2) = 1.0;
  const Eigen::Vector2d innovation(y[0] - range, wrap_angle(y[1] - m[2]));
  last_update_ = measurement_update(belief_, innovation, H, R_, context.range);
}

// The exact arc: psi moves by r dt, the position by u times the integral of (cos, sin)(psi).
void SpeedUnicycleEkf::predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) {
  const double v = u[0], r = u[1], psi = belief_.mean[2], psi1 = psi + r * dt;
  speed_ = v;
  double dx, dy, dx_dpsi, dy_dpsi;
  if (std::abs(r * dt) > 1e-9) {
    dx = v / r * (std::sin(psi1) - std::sin(psi));
    dy = -v / r * (std::cos(psi1) - std::cos(psi));
    dx_dpsi = v / r * (std::cos(psi1) - std::cos(psi));
    dy_dpsi = v / r * (std::sin(psi1) - std::sin(psi));
  } else {
    dx = v * dt * std::cos(psi);
    dy = v * dt * std::sin(psi);
    dx_dpsi = -dy;
    dy_dpsi = dx;
  }
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = dx_dpsi;
  F(1, 2) = dy_dpsi;
  const Eigen::Vector2d shift = next.position - now.position;
  belief_.mean = Eigen::Vector3d(belief_.mean[0] + dx - shift.x(), belief_.mean[1] + dy - shift.y(), psi1);
  predict_covariance(belief_, F, Q_);
}

RelativeKinematics SpeedUnicycleEkf::relative_kinematics(const TargetState& target) const {
  const Eigen::VectorXd& m = belief_.mean;
  return {m.head<2>(), speed_ * Eigen::Vector2d(std::cos(m[2]), std::sin(m[2])) - target.velocity};
}

}  // namespace obs_track
