#include "obs_track/vehicles/unicycle/unicycle_backup.hpp"

#include "obs_track/vehicles/unicycle_backup_laws.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {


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
