#include "obs_track/vehicles/speed_unicycle/speed_unicycle.hpp"

#include <cmath>

#include "obs_track/math/observability.hpp"

namespace obs_track {

namespace {

// The speed is a state only to be seen: each segment starts it at the held command, and it stays
// there (v' = 0), so the state after a sample says how fast the vehicle moved over it.
class SpeedUnicyclePlant final : public Plant {
 public:
  int size() const override { return 4; }
  void hold(const Eigen::VectorXd& u) override {
    speed_ = u[0];
    turn_rate_ = u[1];
  }
  void begin_segment(double, double* x) override { x[3] = speed_; }
  void rhs(double, const double* x, double* xdot) const override {
    xdot[0] = x[3] * std::cos(x[2]);
    xdot[1] = x[3] * std::sin(x[2]);
    xdot[2] = turn_rate_;
    xdot[3] = 0.0;
  }

 private:
  double speed_ = 0.0, turn_rate_ = 0.0;
};

}  // namespace

std::unique_ptr<Plant> SpeedUnicycle::make_plant() const { return std::make_unique<SpeedUnicyclePlant>(); }

Eigen::VectorXd SpeedUnicycle::measure(const Eigen::VectorXd& x, const TargetState& target) const {
  const Eigen::Vector2d rel = x.head<2>() - target.position;
  return Eigen::Vector2d(std::sqrt(rel.squaredNorm() + target.depth * target.depth), x[2]);
}

RelativeKinematics SpeedUnicycle::relative(const Eigen::VectorXd& x, const TargetState& target) const {
  return {x.head<2>() - target.position, Eigen::Vector2d(x[3] * std::cos(x[2]), x[3] * std::sin(x[2])) - target.velocity};
}

Eigen::VectorXd SpeedUnicycle::feedback_state(const Eigen::Vector2d& rel, const Eigen::VectorXd& y) const {
  return Eigen::Vector3d(rel.x(), rel.y(), y[1]);
}

InputBox SpeedUnicycle::input_box(const Feedback&, double) const {
  InputBox box;
  box.lower = Eigen::Vector2d(params_.speed_min, -params_.turn_rate_max);
  box.upper = Eigen::Vector2d(params_.speed_max, params_.turn_rate_max);
  return box;
}

RelativeMotion SpeedUnicycle::relative_motion(const Feedback& fb) const {
  const double c = std::cos(fb.state[2]), s = std::sin(fb.state[2]);
  RelativeMotion m;
  m.position = Eigen::Vector3d(fb.state[0], fb.state[1], -fb.target.depth);
  m.velocity = Eigen::Vector3d(-fb.target.velocity.x(), -fb.target.velocity.y(), 0.0);
  m.velocity_gain = Eigen::MatrixXd::Zero(3, 2);
  m.velocity_gain(0, 0) = c;
  m.velocity_gain(1, 0) = s;
  m.acceleration = Eigen::Vector3d(-fb.target.acceleration.x(), -fb.target.acceleration.y(), 0.0);
  m.acceleration_gain = Eigen::MatrixXd::Zero(3, 2);
  // a_x = -s u r, a_y = c u r: u^T C u / 2 with C = [[0, -s], [-s, 0]] and [[0, c], [c, 0]].
  m.acceleration_curvature[0] = (Eigen::Matrix2d() << 0.0, -s, -s, 0.0).finished();
  m.acceleration_curvature[1] = (Eigen::Matrix2d() << 0.0, c, c, 0.0).finished();
  return m;
}

double SpeedUnicycle::full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                                           const Eigen::VectorXd& u) const {
  const Eigen::Vector2d p = x.head<2>() - target.position;
  const double speed = u.size() > 0 ? u[0] : 0.0;
  const Eigen::Vector2d v = speed * Eigen::Vector2d(std::cos(x[2]), std::sin(x[2])) - target.velocity;
  return inverse_condition_number_2x2(p.x(), p.y(), v.x(), v.y());
}

}  // namespace obs_track
