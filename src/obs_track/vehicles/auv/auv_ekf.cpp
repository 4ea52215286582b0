#include "obs_track/vehicles/auv/auv_ekf.hpp"

#include "obs_track/estimation/heading_speed_covariance_model.hpp"

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/AutoDiff>

#include "obs_track/estimation/heading_speed_prediction.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"

namespace obs_track {

namespace {

Eigen::Vector4d squares(const std::array<double, 4>& stds) {
  return Eigen::Vector4d(stds[0], stds[1], stds[2], stds[3]).cwiseAbs2();
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

AuvEkf::AuvEkf(const AuvEkfParams& p, double speed_max, const Eigen::Vector4d& initial_mean, double target_depth)
    : speed_max_(speed_max), target_depth_(target_depth) {
  belief_.mean = initial_mean;
  belief_.covariance = squares(p.initial_std).asDiagonal();
  Q_ = squares(p.process_std).asDiagonal();
  const Eigen::Vector4d r = squares(p.measurement_std);  // [range, depth, heading, speed]
  range_heading_speed_var_ = Eigen::Vector3d(r[0], r[2], r[3]);
  depth_var_ = r[1];
}

RelativeKinematics AuvEkf::relative_kinematics(const TargetState& target) const {
  const Eigen::VectorXd& m = belief_.mean;
  return {m.head<2>(), Eigen::Vector2d(m[3] * std::cos(m[2]), m[3] * std::sin(m[2])) - target.velocity};
}

void AuvEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  const Eigen::VectorXd& m = belief_.mean;
  const double dz = y[1] - target_depth_;
  const double range = std::sqrt(m[0] * m[0] + m[1] * m[1] + dz * dz);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, 4);
  if (range > 0.0) H.row(0) << m[0] / range, m[1] / range, 0.0, 0.0;
  H(1, 2) = 1.0;
  H(2, 3) = 1.0;
  Eigen::Vector3d r = range_heading_speed_var_;
  if (range > 0.0) r[0] += (dz / range) * (dz / range) * depth_var_;
  const Eigen::MatrixXd R = r.asDiagonal();
  const Eigen::Vector3d innovation(y[0] - range, wrap_angle(y[2] - m[2]), y[3] - m[3]);
  last_update_ = measurement_update(belief_, innovation, H, R, context.range);
}

void AuvEkf::predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) {
  // [a, r, w]: the heave rate does not move [x_r, y_r, psi, v].
  predict_heading_speed_belief(belief_, u[0], u[1], dt, speed_max_, Q_, now, next);
  target_depth_ = next.depth;
}

std::shared_ptr<const CovarianceModel> AuvEkf::covariance_model(double dt) const {
  HeadingSpeedEkfModel m;
  m.Q = Q_;
  m.R = range_heading_speed_var_;
  m.input_map = Eigen::MatrixXd::Zero(2, 3);
  m.input_map(0, 1) = 1.0;  // psi' = r
  m.input_map(1, 0) = 1.0;  // v' = a
  m.range_3d = true;
  return std::make_shared<HeadingSpeedCovarianceModel>(m, dt);
}

}  // namespace obs_track
