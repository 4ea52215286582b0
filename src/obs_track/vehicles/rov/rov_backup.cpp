#include "obs_track/vehicles/rov/rov_backup.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/vehicles/rov/rov.hpp"

namespace obs_track {

double rov_stop_command(double x, double x_max, double time_constant, double step) {
  const double e = std::exp(-step / time_constant);
  return std::clamp(-x * e / -std::expm1(-step / time_constant), -x_max, x_max);
}

namespace {

using Fb = RovFeedbackIndex;

class RovBackup final : public BackupModel {
 public:
  RovBackup(const RovParams& p, const Feedback& fb, BackupLaw law) : p_(p), law_(law), target_depth_(fb.target.depth) {
    const Eigen::VectorXd& s = fb.state;
    x0_.resize(8);
    x0_ << s[Fb::x_r], s[Fb::y_r], s[Fb::z] - fb.target.depth, s[Fb::psi], s[Fb::u], s[Fb::v], s[Fb::w], s[Fb::r];
  }
  Eigen::VectorXd initial_state() const override { return x0_; }
  Eigen::Index inputs() const override { return 4; }
  void derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) const override {
    const double c = std::cos(x[3]), s = std::sin(x[3]);
    dx.resize(8);
    dx << x[4] * c - x[5] * s, x[4] * s + x[5] * c, x[6], x[7], (u[0] - x[4]) / p_.surge_time_constant,
        (u[1] - x[5]) / p_.sway_time_constant, (u[2] - x[6]) / p_.heave_time_constant,
        (u[3] - x[7]) / p_.yaw_rate_time_constant;
  }
  void backup_input(const Eigen::VectorXd& x, const Eigen::Vector3d& relative, const Eigen::Vector3d& target_velocity,
                    double step, Eigen::VectorXd& u) const override {
    u.resize(4);
    const double c = std::cos(x[3]), s = std::sin(x[3]);
    u[0] = rov_stop_command(x[4], p_.surge_max, p_.surge_time_constant, step);
    u[1] = rov_stop_command(x[5], p_.sway_max, p_.sway_time_constant, step);
    u[2] = rov_stop_command(x[6], p_.heave_max, p_.heave_time_constant, step);
    u[3] = rov_stop_command(x[7], p_.yaw_rate_max, p_.yaw_rate_time_constant, step);
    if (law_ == BackupLaw::turn_away) {
      // The line of sight (target to ROV) in the body frame: R(psi)^T (x_r, y_r).
      const double bx = c * relative.x() + s * relative.y(), by = -s * relative.x() + c * relative.y();
      u[0] = p_.surge_max * backup_sat(bx / 0.25);
      u[1] = p_.sway_max * backup_sat(by / 0.25);
      const double depth = x[2] + target_depth_;
      const double away = p_.heave_max * backup_sat(relative.z() / 0.25);
      u[2] = std::clamp(std::max(away, rov_surface_bound(p_, depth, x[6], step)), -p_.heave_max, p_.heave_max);
    } else if (law_ == BackupLaw::match) {
      const double bx = c * target_velocity.x() + s * target_velocity.y();
      const double by = -s * target_velocity.x() + c * target_velocity.y();
      u[0] = std::clamp(bx, -p_.surge_max, p_.surge_max);
      u[1] = std::clamp(by, -p_.sway_max, p_.sway_max);
    }
  }

 private:
  RovParams p_;
  BackupLaw law_;
  double target_depth_;
  Eigen::VectorXd x0_;
};

}  // namespace

std::unique_ptr<BackupModel> rov_backup_model(const RovParams& params, const Feedback& feedback, BackupLaw law) {
  return std::make_unique<RovBackup>(params, feedback, law);
}

}  // namespace obs_track
