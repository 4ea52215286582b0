#include "obs_track/control/barriers/glider_relative_motion.hpp"

#include <Eigen/Geometry>

#include "obs_track/vehicles/glider.hpp"
#include "obs_track/vehicles/glider_model.hpp"

namespace obs_track {

GliderRelativeMotion glider_relative_motion(const GliderParams& model, const Feedback& fb) {
  using Index = GliderFeedbackIndex;
  const Eigen::VectorXd& s = fb.state;
  const Eigen::Matrix3d R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  const Eigen::Vector3d v = s.segment<3>(Index::v1), w = s.segment<3>(Index::w1);
  const Eigen::Vector3d target_velocity(fb.target.velocity.x(), fb.target.velocity.y(), 0.0);
  const Eigen::Vector3d target_acceleration(fb.target.acceleration.x(), fb.target.acceleration.y(), 0.0);

  GliderRelativeMotion m;
  m.position = Eigen::Vector3d(s[Index::x_r], s[Index::y_r], s[Index::depth] - fb.target.depth);
  m.velocity = R * v - target_velocity;
  auto acceleration = [&](double m0, double delta) -> Eigen::Vector3d {
    const Eigen::Vector3d v_dot = glider_accelerations(model, R, v, w, GliderInput{m0, 0.0, delta}).v_dot;
    return R * (w.cross(v) + v_dot) - target_acceleration;
  };
  m.base = acceleration(0.0, 0.0);
  const Eigen::Vector3d plus = acceleration(0.0, 1.0), minus = acceleration(0.0, -1.0);
  m.per_m0 = acceleration(1.0, 0.0) - m.base;
  m.per_delta = 0.5 * (plus - minus);
  m.per_delta2 = 0.5 * (plus + minus) - m.base;
  return m;
}

BarrierCondition glider_condition(const GliderRelativeMotion& m, double value, double drift,
                                  const Eigen::Vector3d& weight) {
  BarrierCondition c;
  c.value = value;
  c.drift = drift + weight.dot(m.base);
  c.gain = Eigen::Vector3d(weight.dot(m.per_m0), 0.0, weight.dot(m.per_delta));
  c.curvature = Eigen::Matrix3d::Zero();
  c.curvature(2, 2) = 2.0 * weight.dot(m.per_delta2);
  return c;
}

}  // namespace obs_track
