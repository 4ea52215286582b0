#include "obs_track/vehicles/glider/glider_ekf.hpp"

#include <cmath>

#include "obs_track/estimation/position_covariance_model.hpp"
#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"

namespace obs_track {

namespace {
using Meas = GliderMeasurementIndex;
}  // namespace

GliderEkf::GliderEkf(const GliderEkfParams& p, const Eigen::Vector2d& initial_mean, double target_depth)
    : process_var_(p.process_std * p.process_std), range_var_(p.range_std * p.range_std), target_depth_(target_depth) {
  belief_.mean = initial_mean;
  belief_.covariance = Eigen::Matrix2d::Identity() * (p.initial_std * p.initial_std);
}

Eigen::Vector2d GliderEkf::measured_horizontal_velocity(const Eigen::VectorXd& y) {
  const Eigen::Matrix3d R = rotation_from_euler(y[Meas::roll], y[Meas::pitch], y[Meas::yaw]);
  return (R * y.segment<3>(Meas::v1)).head<2>();
}

void GliderEkf::predict(const Eigen::VectorXd&, double dt, const TargetState& now, const TargetState& next) {
  pending_ = true;
  pending_dt_ = dt;
  pending_target_shift_ = next.position - now.position;
  target_depth_ = next.depth;  // the depth at the next update (constant on most paths)
}

void GliderEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  const Eigen::Vector2d velocity = measured_horizontal_velocity(y);
  if (pending_ && have_last_) {
    // x_r(k+1) = x_r(k) + dt (v(k) + v(k+1)) / 2 - target shift; F = I.
    belief_.mean += 0.5 * pending_dt_ * (last_velocity_ + velocity) - pending_target_shift_;
    predict_covariance(belief_, Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Identity() * process_var_);
  }
  pending_ = false;
  last_velocity_ = velocity;
  have_last_ = true;

  // 3D range with the measured depth difference: h = sqrt(x_r^2 + y_r^2 + dz^2).
  const double dz = y[Meas::depth] - target_depth_;
  const Eigen::Vector2d m = belief_.mean.head<2>();
  const double range = std::sqrt(m.squaredNorm() + dz * dz);
  Eigen::MatrixXd H(1, 2);
  H << (range > 0 ? m.x() / range : 0.0), (range > 0 ? m.y() / range : 0.0);
  last_update_ = measurement_update(belief_, Eigen::VectorXd::Constant(1, y[Meas::range] - range), H, Eigen::MatrixXd::Constant(1, 1, range_var_), context.range);
}

RelativeKinematics GliderEkf::relative_kinematics(const TargetState& target) const {
  return {belief_.mean.head<2>(), last_velocity_ - target.velocity};
}

std::shared_ptr<const CovarianceModel> GliderEkf::covariance_model(double dt) const {
  return std::make_shared<PositionCovarianceModel>(process_var_, range_var_, dt);
}

}  // namespace obs_track
