#include "obs_track/vehicles/auv/auv_backup.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/vehicles/unicycle_backup_laws.hpp"

namespace obs_track {

namespace {

class AuvBackup final : public BackupModel {
 public:
  AuvBackup(const AuvParams& p, const Feedback& fb, BackupLaw law) : p_(p), law_(law), target_depth_(fb.target.depth) {
    // Feedback state [x_r, y_r, psi, v, z] (vehicles/auv/auv.hpp).
    x0_.resize(5);
    x0_ << fb.state[0], fb.state[1], fb.state[4] - fb.target.depth, fb.state[2], fb.state[3];
  }
  Eigen::VectorXd initial_state() const override { return x0_; }
  Eigen::Index inputs() const override { return 3; }
  void derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) const override {
    dx.resize(5);
    dx << x[4] * std::cos(x[3]), x[4] * std::sin(x[3]), u[2], u[1], u[0];
  }
  void backup_input(const Eigen::VectorXd& x, const Eigen::Vector3d& relative, const Eigen::Vector3d& target_velocity,
                    double step, Eigen::VectorXd& u) const override {
    u.resize(3);
    if (law_ == BackupLaw::match) {
      const Eigen::Vector2d h = match_input(x[3], x[4], target_velocity, p_.accel_max, p_.turn_rate_max, step);
      u << h[0], h[1], 0.0;  // the target's depth is constant: hold the depth
      return;
    }
    u[0] = -std::clamp(x[4] / step, -p_.accel_max, p_.accel_max);
    u[1] = 0.0;
    u[2] = 0.0;
    if (law_ == BackupLaw::turn_away) {
      u[1] = turn_away_rate(x[3], x[4], relative, p_.turn_rate_max, p_.speed_max);
      const double depth = x[2] + target_depth_;
      u[2] = std::max(p_.heave_rate_max * backup_sat(relative.z() / 0.25), std::min(0.0, -depth / step));
    }
  }

 private:
  AuvParams p_;
  BackupLaw law_;
  double target_depth_;
  Eigen::VectorXd x0_;
};

}  // namespace

std::unique_ptr<BackupModel> auv_backup_model(const AuvParams& params, const Feedback& feedback, BackupLaw law) {
  return std::make_unique<AuvBackup>(params, feedback, law);
}

}  // namespace obs_track
