#include "obs_track/vehicles/unicycle_backup_laws.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/vehicles/backup_model.hpp"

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

}  // namespace obs_track
