#include "obs_track/vehicles/unicycle_backup.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

double turn_away_rate(double psi, double v, const Eigen::Vector3d& relative, double turn_rate_max, double speed_max) {
  // q: toward the target (minus the relative position), horizontal.
  const double qx = -relative.x(), qy = -relative.y();
  const double q = std::hypot(qx, qy);
  if (!(q > 0.0)) return 0.0;
  // (v e_psi) x q / |q| > 0: the target is on the velocity's left; turn right (psi' < 0).
  const double cross = v * (std::cos(psi) * qy - std::sin(psi) * qx) / q;
  return -turn_rate_max * backup_sat(cross / (0.25 * speed_max));
}

Eigen::Vector2d match_input(double psi, double v, const Eigen::Vector3d& target_velocity, double accel_max,
                            double turn_rate_max, double step) {
  const double c = std::cos(psi), s = std::sin(psi);
  const double along = c * target_velocity.x() + s * target_velocity.y();
  const double across = c * target_velocity.y() - s * target_velocity.x();
  // sin(2 e), e the angle from the heading to v_t: continuous in the state (a law that jumps
  // makes h_b jump), zero on v_t's line forward and reversing, of the sign that turns onto the
  // nearer of the two. (0.01 m/s)^2 keeps it finite for a target at rest.
  const double turn = 2.0 * along * across / (along * along + across * across + 1e-4);
  return Eigen::Vector2d(std::clamp((along - v) / step, -accel_max, accel_max),
                         std::clamp(2.0 * turn, -turn_rate_max, turn_rate_max));
}

namespace {

class UnicycleBackup final : public BackupModel {
 public:
  UnicycleBackup(const UnicycleParams& p, const Feedback& fb, BackupLaw law) : p_(p), law_(law) {
    x0_.resize(5);
    x0_ << fb.state[0], fb.state[1], 0.0, fb.state[2], fb.state[3];
  }
  Eigen::VectorXd initial_state() const override { return x0_; }
  Eigen::Index inputs() const override { return 2; }
  void derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) const override {
    dx.resize(5);
    dx << x[4] * std::cos(x[3]), x[4] * std::sin(x[3]), 0.0, u[1], u[0];
  }
  void backup_input(const Eigen::VectorXd& x, const Eigen::Vector3d& relative, const Eigen::Vector3d& target_velocity,
                    double step, Eigen::VectorXd& u) const override {
    u.resize(2);
    if (law_ == BackupLaw::match) {
      u = match_input(x[3], x[4], target_velocity, p_.accel_max, p_.turn_rate_max, step);
      return;
    }
    u[0] = -std::clamp(x[4] / step, -p_.accel_max, p_.accel_max);
    u[1] = law_ == BackupLaw::turn_away ? turn_away_rate(x[3], x[4], relative, p_.turn_rate_max, p_.speed_max) : 0.0;
  }

 private:
  UnicycleParams p_;
  BackupLaw law_;
  Eigen::VectorXd x0_;
};

}  // namespace

std::unique_ptr<BackupModel> unicycle_backup_model(const UnicycleParams& params, const Feedback& feedback, BackupLaw law) {
  return std::make_unique<UnicycleBackup>(params, feedback, law);
}

}  // namespace obs_track
