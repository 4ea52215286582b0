#include "obs_track/vehicles/auv/auv.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/auv/auv_backup.hpp"

namespace obs_track {

namespace {

// The true AUV. As the unicycle's plant: v' = a until |v| reaches vmax, then v is held at the
// bound (mode `saturated`) for the rest of the sample; the event ends the free segment exactly
// where the bound is reached. The depth follows the held heave rate.
class AuvPlant final : public Plant {
 public:
  explicit AuvPlant(const AuvParams& p) : vmax_(p.speed_max) {}

  int size() const override { return 5; }
  void hold(const Eigen::VectorXd& u) override {
    a_ = u[0];
    r_ = u[1];
    w_ = u[2];
  }

  void rhs(double, const double* x, double* xdot) const override {
    xdot[0] = x[4] * std::cos(x[3]);
    xdot[1] = x[4] * std::sin(x[3]);
    xdot[2] = w_;
    xdot[3] = r_;
    xdot[4] = saturated_ ? 0.0 : a_;
  }

  int event_count() const override { return 1; }
  void events(double, const double* x, double* g) const override {
    if (saturated_ || a_ == 0.0) {
      g[0] = 1.0;
    } else {
      g[0] = a_ > 0.0 ? vmax_ - x[4] : x[4] + vmax_;
    }
  }
  void on_event(double, double* x, const int*) override { saturate(x); }

  void begin_segment(double, double* x) override {
    saturated_ = false;
    if ((a_ > 0.0 && x[4] >= vmax_) || (a_ < 0.0 && x[4] <= -vmax_)) saturate(x);
  }

 private:
  void saturate(double* x) {
    saturated_ = true;
    x[4] = a_ > 0.0 ? vmax_ : -vmax_;
  }

  double vmax_;
  double a_ = 0.0, r_ = 0.0, w_ = 0.0;
  bool saturated_ = false;
};

// Of a box row whose bounds crossed (a noisy measurement far beyond a limit): the bound that
// pushes back toward the limit as hard as allowed.
void uncross(double& lo, double& hi, double toward) {
  if (lo > hi) lo = hi = toward;
}

}  // namespace

std::unique_ptr<Plant> Auv::make_plant() const { return std::make_unique<AuvPlant>(params_); }

Eigen::VectorXd Auv::measure(const Eigen::VectorXd& x, const TargetState& target) const {
  const Eigen::Vector3d rel(x[0] - target.position.x(), x[1] - target.position.y(), x[2] - target.depth);
  Eigen::VectorXd y(4);
  y << rel.norm(), x[2], x[3], x[4];
  return y;
}

RelativeKinematics Auv::relative(const Eigen::VectorXd& x, const TargetState& target) const {
  return {x.head<2>() - target.position,
          Eigen::Vector2d(x[4] * std::cos(x[3]), x[4] * std::sin(x[3])) - target.velocity};
}

Eigen::VectorXd Auv::feedback_state(const Eigen::Vector2d& relative_position,
                                    const Eigen::VectorXd& measurement) const {
  Eigen::VectorXd s(5);
  s << relative_position.x(), relative_position.y(), measurement[2], measurement[3], measurement[1];
  return s;
}

InputBox Auv::input_box(const Feedback& feedback, double dt) const {
  const double v = feedback.state[3], z = feedback.state[4];
  // Speed rows: the speed at the next sample, v + a dt, stays within the bound.
  double a_lo = std::max(-params_.accel_max, (-params_.speed_max - v) / dt);
  double a_hi = std::min(params_.accel_max, (params_.speed_max - v) / dt);
  uncross(a_lo, a_hi, v > 0.0 ? -params_.accel_max : params_.accel_max);
  // Surface row: the depth at the next sample, z + w dt, stays >= 0.
  double w_lo = std::max(-params_.heave_rate_max, -z / dt);
  double w_hi = params_.heave_rate_max;
  uncross(w_lo, w_hi, params_.heave_rate_max);
  InputBox box;
  box.lower = Eigen::Vector3d(a_lo, -params_.turn_rate_max, w_lo);
  box.upper = Eigen::Vector3d(a_hi, params_.turn_rate_max, w_hi);
  return box;
}

double Auv::full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                                 const Eigen::VectorXd&) const {
  const Eigen::Vector4d rel(x[0] - target.position.x(), x[1] - target.position.y(), x[3], x[4]);
  return inverse_condition_number(unicycle_observability_matrix(rel, target));
}

RelativeMotion Auv::relative_motion(const Feedback& fb) const {
  const Eigen::VectorXd& s = fb.state;
  const double c = std::cos(s[2]), sn = std::sin(s[2]), v = s[3];
  RelativeMotion m;
  m.position = Eigen::Vector3d(s[0], s[1], s[4] - fb.target.depth);
  m.velocity = Eigen::Vector3d(v * c - fb.target.velocity.x(), v * sn - fb.target.velocity.y(), 0.0);
  m.velocity_gain = Eigen::MatrixXd::Zero(3, 3);
  m.velocity_gain(2, 2) = 1.0;  // dz_r/dt = w
  // d/dt [v cos psi, v sin psi] = a (cos psi, sin psi) + v r (-sin psi, cos psi), minus the
  // target's acceleration; the depth difference's acceleration is 0 while w is held.
  m.acceleration = Eigen::Vector3d(-fb.target.acceleration.x(), -fb.target.acceleration.y(), 0.0);
  m.acceleration_gain = Eigen::MatrixXd::Zero(3, 3);
  m.acceleration_gain(0, 0) = c;
  m.acceleration_gain(0, 1) = -v * sn;
  m.acceleration_gain(1, 0) = sn;
  m.acceleration_gain(1, 1) = v * c;
  return m;
}

std::unique_ptr<BackupModel> Auv::backup_model(const Feedback& feedback, BackupLaw law) const {
  return auv_backup_model(params_, feedback, law);
}

}  // namespace obs_track
