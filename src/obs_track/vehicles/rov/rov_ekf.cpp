#include "obs_track/vehicles/rov/rov_ekf.hpp"

#include <cmath>

#include "obs_track/estimation/position_covariance_model.hpp"
#include "obs_track/vehicles/rov/rov.hpp"

namespace obs_track {

namespace {

using Meas = RovMeasurementIndex;

Eigen::Matrix2d rotation(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

}  // namespace

RovEkf::RovEkf(const RovEkfParams& p, const RovParams& vehicle, const Eigen::Vector4d& initial_mean, double heading,
               double target_depth)
    : vehicle_(vehicle),
      heading_(heading),
      yaw_rate_(0.0),
      target_depth_(target_depth),
      velocity_feedback_(p.velocity_feedback) {
  belief_.mean = initial_mean;
  Eigen::Vector4d p0, q;
  for (int i = 0; i < 4; ++i) {
    p0[i] = p.initial_std[static_cast<std::size_t>(i)] * p.initial_std[static_cast<std::size_t>(i)];
    q[i] = p.process_std[static_cast<std::size_t>(i)] * p.process_std[static_cast<std::size_t>(i)];
  }
  belief_.covariance = p0.asDiagonal();
  Q_ = q.asDiagonal();
  range_var_ = p.measurement_std[0] * p.measurement_std[0];
  depth_var_ = p.measurement_std[1] * p.measurement_std[1];
  velocity_var_ = p.measurement_std[2] * p.measurement_std[2];
}

RelativeKinematics RovEkf::relative_kinematics(const TargetState& target) const {
  const Eigen::VectorXd& m = belief_.mean;
  return {m.head<2>(), rotation(heading_) * m.segment<2>(2) - target.velocity};
}

void RovEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  heading_ = y[Meas::psi];
  yaw_rate_ = y[Meas::r];
  const Eigen::VectorXd& m = belief_.mean;
  const double dz = y[Meas::depth] - target_depth_;
  const double range = std::sqrt(m[0] * m[0] + m[1] * m[1] + dz * dz);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, 4);
  if (range > 0.0) H.row(0) << m[0] / range, m[1] / range, 0.0, 0.0;
  H(1, 2) = 1.0;
  H(2, 3) = 1.0;
  Eigen::Vector3d r(range_var_, velocity_var_, velocity_var_);
  if (range > 0.0) r[0] += (dz / range) * (dz / range) * depth_var_;
  const Eigen::MatrixXd R = r.asDiagonal();
  const Eigen::Vector3d innovation(y[Meas::range] - range, y[Meas::u] - m[2], y[Meas::v] - m[3]);
  last_update_ = measurement_update(belief_, innovation, H, R, context.range);
}

void RovEkf::predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) {
  const RovHorizontalMaps maps = rov_horizontal_maps(vehicle_, heading_, yaw_rate_, u[3], dt);
  const double eu = rov_decay(dt, vehicle_.surge_time_constant), ev = rov_decay(dt, vehicle_.sway_time_constant);
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F.block<2, 2>(0, 2) = maps.from_velocity;
  F(2, 2) = eu;
  F(3, 3) = ev;
  Eigen::VectorXd& m = belief_.mean;
  const Eigen::Vector2d command = u.head<2>();
  const Eigen::Vector2d velocity = m.segment<2>(2);
  m.head<2>() += maps.from_velocity * velocity + maps.from_command * command - (next.position - now.position);
  m[2] = command[0] + (velocity[0] - command[0]) * eu;
  m[3] = command[1] + (velocity[1] - command[1]) * ev;
  predict_covariance(belief_, F, Q_);
  // The heading and yaw rate at the next update come from its measurement; until then (the
  // relative kinematics between predict and update), the prediction's.
  heading_ = rov_heading_at(dt, heading_, yaw_rate_, u[3], vehicle_.yaw_rate_time_constant);
  yaw_rate_ = u[3] + (yaw_rate_ - u[3]) * rov_decay(dt, vehicle_.yaw_rate_time_constant);
  target_depth_ = next.depth;
}

std::shared_ptr<const CovarianceModel> RovEkf::covariance_model(double dt) const {
  return std::make_shared<PositionCovarianceModel>(Q_(0, 0), range_var_, dt);
}

Eigen::VectorXd RovEkf::controller_state(const Vehicle& vehicle, const Eigen::VectorXd& measurement) const {
  Eigen::VectorXd s = vehicle.feedback_state(relative_position(), measurement);
  if (velocity_feedback_ == VelocityFeedback::estimated) {
    s[RovFeedbackIndex::u] = belief_.mean[2];
    s[RovFeedbackIndex::v] = belief_.mean[3];
  }
  return s;
}

const char* to_string(VelocityFeedback feedback) {
  switch (feedback) {
    case VelocityFeedback::measured: return "measured";
    case VelocityFeedback::estimated: return "estimated";
  }
  return "?";
}

}  // namespace obs_track
