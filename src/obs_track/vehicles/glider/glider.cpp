#include "obs_track/vehicles/glider/glider.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/glider/glider_backup.hpp"
#include "obs_track/vehicles/glider/glider_braking.hpp"
#include "obs_track/vehicles/glider/glider_relative_motion.hpp"

namespace obs_track {

namespace {

// The true glider with the inputs held over a sample. R is integrated as nine free numbers,
// so it drifts off SO(3) at the level of the integration error; end_segment projects it back
// after each sample (the state between samples is never seen by anyone else). With slew
// limits on, the held inputs are commands and the actual inputs are states 18-20.
class GliderPlant final : public Plant {
 public:
  explicit GliderPlant(const GliderParams& p) : params_(p), size_(glider_state_size(p)) {}

  int size() const override { return size_; }
  void hold(const Eigen::VectorXd& u) override {
    u_.m0 = u[GliderInputIndex::m0];
    u_.rp1 = u[GliderInputIndex::rp1];
    u_.delta = u[GliderInputIndex::delta];
  }

  void rhs(double, const double* x, double* xdot) const override {
    if (!params_.actuators.slew_limits) return glider_derivative(params_, x, u_, xdot);
    const GliderInput actual = unpack_glider_actuators(x);
    glider_derivative(params_, x, actual, xdot);
    pack_glider_actuators(actuator_derivative(params_.actuators, u_, actual), xdot);
  }

  void end_segment(double, double* x) override {
    GliderState s = unpack_glider_state(x);
    drift_ = (s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!(s.rotation.determinant() > 0.0)) drift_ = std::numeric_limits<double>::infinity();  // a reflection
    s.rotation = orthonormalize(s.rotation);
    pack_glider_state(s, x);
  }

  double rotation_drift() const override { return drift_; }

 private:
  GliderParams params_;
  int size_;
  GliderInput u_;
  double drift_ = 0.0;
};

}  // namespace

std::vector<std::string> Glider::state_names() const {
  std::vector<std::string> names{"x",   "y",   "z",   "r11", "r12", "r13", "r21", "r22", "r23",
                                 "r31", "r32", "r33", "v1",  "v2",  "v3",  "w1",  "w2",  "w3"};
  if (params_.actuators.slew_limits) names.insert(names.end(), {"m0_act", "rp1_act", "delta_act"});
  return names;
}

std::unique_ptr<Plant> Glider::make_plant() const { return std::make_unique<GliderPlant>(params_); }

Eigen::VectorXd Glider::measure(const Eigen::VectorXd& x, const TargetState& target) const {
  const GliderState s = unpack_glider_state(x.data());
  const Eigen::Vector3d rel(s.position.x() - target.position.x(), s.position.y() - target.position.y(),
                            s.position.z() - target.depth);
  const Eigen::Vector3d euler = euler_from_rotation(s.rotation);
  Eigen::VectorXd y(GliderMeasurementIndex::size);
  y << rel.norm(), s.position.z(), euler, s.velocity, s.rate;
  return y;
}

double Glider::depth(const Eigen::VectorXd& x) const { return unpack_glider_state(x.data()).position.z(); }

Eigen::VectorXd Glider::derived(const Eigen::VectorXd& x) const {
  const GliderState s = unpack_glider_state(x.data());
  const FlowAngles flow = flow_angles(s.velocity);
  Eigen::VectorXd d(5);
  d << euler_from_rotation(s.rotation), flow.speed, flow.alpha;
  return d;
}

RelativeKinematics Glider::relative(const Eigen::VectorXd& x, const TargetState& target) const {
  const GliderState s = unpack_glider_state(x.data());
  const Eigen::Vector3d inertial_velocity = s.rotation * s.velocity;
  return {s.position.head<2>() - target.position, inertial_velocity.head<2>() - target.velocity};
}

Eigen::VectorXd Glider::feedback_state(const Eigen::Vector2d& relative_position,
                                       const Eigen::VectorXd& measurement) const {
  Eigen::VectorXd f(GliderFeedbackIndex::size);
  f.head<2>() = relative_position;
  // Everything after the range channel, in order: depth, roll, pitch, yaw, v1..v3, w1..w3.
  f.tail<10>() = measurement.segment<10>(GliderMeasurementIndex::depth);
  return f;
}

InputBox Glider::input_box(const Feedback&, double) const {
  InputBox box;
  box.upper = Eigen::Vector3d(params_.m0_max, params_.rp1_max, params_.delta_max);
  box.lower = -box.upper;
  return box;
}

double Glider::full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                                    const Eigen::VectorXd&) const {
  // Depth, attitude, body velocity and rate are measured directly, so their rows of the full
  // observability matrix are identity blocks; the only rank-relevant block is the compressed
  // O_p of paper Eq. (22) in the horizontal relative position, [[x_r, y_r], [v_xr, v_yr]]
  // (the range gradient and that of its first Lie derivative, as for the unicycle, Eq. 15).
  const RelativeKinematics k = relative(x, target);
  return inverse_condition_number_2x2(k.position.x(), k.position.y(), k.velocity.x(), k.velocity.y());
}

RelativeMotion Glider::relative_motion(const Feedback& feedback) const {
  return glider_relative_motion(params_, feedback);
}

std::optional<RelativeMotion> Glider::steady_turn_motion(const Feedback& feedback, double turn_gain) const {
  return glider_steady_turn_motion(feedback, turn_gain);
}

std::optional<double> Glider::braking_deceleration(const Feedback&) const {
  return glider_braking_deceleration(params_);
}

std::unique_ptr<BackupModel> Glider::backup_model(const Feedback& feedback, BackupLaw law) const {
  return glider_backup_model(params_, feedback, law);
}

}  // namespace obs_track
