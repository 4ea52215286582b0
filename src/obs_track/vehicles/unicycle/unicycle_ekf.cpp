#include "obs_track/vehicles/unicycle/unicycle_ekf.hpp"

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/AutoDiff>

#include "obs_track/estimation/heading_speed_covariance_model.hpp"
#include "obs_track/estimation/heading_speed_prediction.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"

namespace obs_track {

namespace {

Eigen::VectorXd squares(const auto& stds) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(stds.size()));
  for (std::size_t i = 0; i < stds.size(); ++i) d[static_cast<Eigen::Index>(i)] = stds[i] * stds[i];
  return d;
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

UnicycleEkf::UnicycleEkf(const EkfParams& p, double speed_max, const Eigen::Vector4d& initial_mean)
    : speed_max_(speed_max) {
  belief_.mean = initial_mean;
  belief_.covariance = squares(p.initial_std).asDiagonal();
  Q_ = squares(p.process_std).asDiagonal();
  R_ = squares(p.measurement_std).asDiagonal();
}

RelativeKinematics UnicycleEkf::relative_kinematics(const TargetState& target) const {
  const Eigen::VectorXd& m = belief_.mean;
  return {m.head<2>(), Eigen::Vector2d(m[3] * std::cos(m[2]), m[3] * std::sin(m[2])) - target.velocity};
}

void UnicycleEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  const Eigen::VectorXd& m = belief_.mean;
  const double range = std::hypot(m[0], m[1]);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, 4);
  if (range > 0.0) H.row(0) << m[0] / range, m[1] / range, 0.0, 0.0;
  H(1, 2) = 1.0;
  H(2, 3) = 1.0;
  const Eigen::Vector3d innovation(y[0] - range, wrap_angle(y[1] - m[2]), y[2] - m[3]);
  last_update_ = measurement_update(belief_, innovation, H, R_, context.range);
}


void UnicycleEkf::predict(const Eigen::VectorXd& u, double dt, const TargetState& now,
                          const TargetState& next) {
  predict_heading_speed_belief(belief_, u[0], u[1], dt, speed_max_, Q_, now, next);
}

std::shared_ptr<const CovarianceModel> UnicycleEkf::covariance_model(double dt) const {
  HeadingSpeedEkfModel m;
  m.Q = Q_;
  m.R = R_.diagonal();
  m.input_map = Eigen::MatrixXd::Zero(2, 2);
  m.input_map(0, 1) = 1.0;  // psi' = u2
  m.input_map(1, 0) = 1.0;  // v' = u1
  return std::make_shared<HeadingSpeedCovarianceModel>(m, dt);
}

}  // namespace obs_track
