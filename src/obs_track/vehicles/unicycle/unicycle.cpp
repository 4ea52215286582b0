#include "obs_track/vehicles/unicycle/unicycle.hpp"

#include <cmath>

#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/unicycle/unicycle_backup.hpp"

namespace obs_track {

namespace {

// The true unicycle with its speed bound: v' = u1 until |v| reaches vmax, then v is held at
// the bound (mode `saturated`) for the rest of the sample. The event ends the free segment
// exactly where the bound is reached.
class UnicyclePlant final : public Plant {
 public:
  explicit UnicyclePlant(const UnicycleParams& p) : vmax_(p.speed_max) {}

  int size() const override { return 4; }
  void hold(const Eigen::VectorXd& u) override {
    u1_ = u[0];
    u2_ = u[1];
  }

  void rhs(double, const double* x, double* xdot) const override {
    xdot[0] = x[3] * std::cos(x[2]);
    xdot[1] = x[3] * std::sin(x[2]);
    xdot[2] = u2_;
    xdot[3] = saturated_ ? 0.0 : u1_;
  }

  int event_count() const override { return 1; }
  void events(double, const double* x, double* g) const override {
    if (saturated_ || u1_ == 0.0) {
      g[0] = 1.0;
    } else {
      g[0] = u1_ > 0.0 ? vmax_ - x[3] : x[3] + vmax_;
    }
  }
  void on_event(double, double* x, const int*) override { saturate(x); }

  void begin_segment(double, double* x) override {
    saturated_ = false;
    if ((u1_ > 0.0 && x[3] >= vmax_) || (u1_ < 0.0 && x[3] <= -vmax_)) saturate(x);
  }

 private:
  void saturate(double* x) {
    saturated_ = true;
    x[3] = u1_ > 0.0 ? vmax_ : -vmax_;
  }

  double vmax_;
  double u1_ = 0.0, u2_ = 0.0;
  bool saturated_ = false;
};

}  // namespace

std::unique_ptr<Plant> Unicycle::make_plant() const { return std::make_unique<UnicyclePlant>(params_); }

Eigen::VectorXd Unicycle::measure(const Eigen::VectorXd& x, const TargetState& target) const {
  const Eigen::Vector2d rel = x.head<2>() - target.position;
  return Eigen::Vector3d(rel.norm(), x[2], x[3]);
}

RelativeKinematics Unicycle::relative(const Eigen::VectorXd& x, const TargetState& target) const {
  return {x.head<2>() - target.position,
          Eigen::Vector2d(x[3] * std::cos(x[2]), x[3] * std::sin(x[2])) - target.velocity};
}

Eigen::VectorXd Unicycle::feedback_state(const Eigen::Vector2d& relative_position,
                                         const Eigen::VectorXd& measurement) const {
  return Eigen::Vector4d(relative_position.x(), relative_position.y(), measurement[1], measurement[2]);
}

InputBox Unicycle::input_box(const Feedback& feedback, double dt) const {
  const double v = feedback.state[3];
  // Speed rows: the speed at the next sample, v + u1 dt, stays within the bound.
  double lo = std::max(-params_.accel_max, (-params_.speed_max - v) / dt);
  double hi = std::min(params_.accel_max, (params_.speed_max - v) / dt);
  if (lo > hi) {
    // A noisy speed far beyond the bound: brake as hard as allowed toward it.
    lo = hi = v > 0.0 ? -params_.accel_max : params_.accel_max;
  }
  InputBox box;
  box.lower = Eigen::Vector2d(lo, -params_.turn_rate_max);
  box.upper = Eigen::Vector2d(hi, params_.turn_rate_max);
  return box;
}

RelativeMotion Unicycle::relative_motion(const Feedback& fb) const {
  const double c = std::cos(fb.state[2]), sn = std::sin(fb.state[2]), v = fb.state[3];
  RelativeMotion m;
  m.position = Eigen::Vector3d(fb.state[0], fb.state[1], 0.0);
  m.velocity = Eigen::Vector3d(v * c - fb.target.velocity.x(), v * sn - fb.target.velocity.y(), 0.0);
  m.acceleration = Eigen::Vector3d(-fb.target.acceleration.x(), -fb.target.acceleration.y(), 0.0);
  m.acceleration_gain = Eigen::MatrixXd::Zero(3, 2);
  m.acceleration_gain(0, 0) = c;
  m.acceleration_gain(1, 0) = sn;
  m.acceleration_gain(0, 1) = -v * sn;
  m.acceleration_gain(1, 1) = v * c;
  return m;
}

std::unique_ptr<BackupModel> Unicycle::backup_model(const Feedback& feedback, BackupLaw law) const {
  return unicycle_backup_model(params_, feedback, law);
}

double Unicycle::full_observability_inverse_condition(const Eigen::VectorXd& x,
                                                      const TargetState& target,
                                                      const Eigen::VectorXd&) const {
  const Eigen::Vector4d rel(x[0] - target.position.x(), x[1] - target.position.y(), x[2], x[3]);
  return inverse_condition_number(unicycle_observability_matrix(rel, target));
}

}  // namespace obs_track
