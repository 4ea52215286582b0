#include "obs_track/vehicles/glider/glider_relative_motion.hpp"

#include <Eigen/Geometry>

#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"

namespace obs_track {

RelativeMotion glider_relative_motion(const GliderParams& model, const Feedback& fb) {
  using Index = GliderFeedbackIndex;
  const Eigen::VectorXd& s = fb.state;
  const Eigen::Matrix3d R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  const Eigen::Vector3d v = s.segment<3>(Index::v1), w = s.segment<3>(Index::w1);
  const Eigen::Vector3d target_velocity(fb.target.velocity.x(), fb.target.velocity.y(), 0.0);
  const Eigen::Vector3d target_acceleration(fb.target.acceleration.x(), fb.target.acceleration.y(), 0.0);

  RelativeMotion m;
  m.position = Eigen::Vector3d(s[Index::x_r], s[Index::y_r], s[Index::depth] - fb.target.depth);
  m.velocity = R * v - target_velocity;
  auto acceleration = [&](double m0, double delta) -> Eigen::Vector3d {
    const Eigen::Vector3d v_dot = glider_accelerations(model, R, v, w, GliderInput{m0, 0.0, delta}).v_dot;
    return R * (w.cross(v) + v_dot) - target_acceleration;
  };
  m.acceleration = acceleration(0.0, 0.0);
  const Eigen::Vector3d plus = acceleration(0.0, 1.0), minus = acceleration(0.0, -1.0);
  m.acceleration_gain = Eigen::MatrixXd::Zero(3, GliderInputIndex::size);
  m.acceleration_gain.col(GliderInputIndex::m0) = acceleration(1.0, 0.0) - m.acceleration;
  m.acceleration_gain.col(GliderInputIndex::delta) = 0.5 * (plus - minus);
  const Eigen::Vector3d per_delta2 = 0.5 * (plus + minus) - m.acceleration;
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd& C = m.acceleration_curvature[static_cast<std::size_t>(i)];
    C = Eigen::MatrixXd::Zero(GliderInputIndex::size, GliderInputIndex::size);
    C(GliderInputIndex::delta, GliderInputIndex::delta) = 2.0 * per_delta2[i];
  }
  return m;
}

RelativeMotion glider_steady_turn_motion(const Feedback& fb, double turn_gain) {
  using Index = GliderFeedbackIndex;
  const Eigen::VectorXd& s = fb.state;
  const Eigen::Matrix3d R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  const Eigen::Vector3d v_inertial = R * s.segment<3>(Index::v1);
  const Eigen::Vector2d vh = v_inertial.head<2>();
  const double speed_h = vh.norm();
  RelativeMotion m;
  m.position = Eigen::Vector3d(s[Index::x_r], s[Index::y_r], s[Index::depth] - fb.target.depth);
  m.velocity = v_inertial - Eigen::Vector3d(fb.target.velocity.x(), fb.target.velocity.y(), 0.0);
  m.acceleration = Eigen::Vector3d(-fb.target.acceleration.x(), -fb.target.acceleration.y(), 0.0);
  // V_h psi' n = G V_h^2 delta n and V_h n = (-v_hy, v_hx): per delta G V_h (-v_hy, v_hx).
  m.acceleration_gain = Eigen::MatrixXd::Zero(3, GliderInputIndex::size);
  m.acceleration_gain(0, GliderInputIndex::delta) = -turn_gain * speed_h * vh.y();
  m.acceleration_gain(1, GliderInputIndex::delta) = turn_gain * speed_h * vh.x();
  return m;
}

}  // namespace obs_track
