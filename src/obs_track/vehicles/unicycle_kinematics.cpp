#include "obs_track/vehicles/unicycle_kinematics.hpp"

namespace obs_track {

BarrierTerms unicycle_barrier(const Eigen::Vector4d& s, const TargetState& target) {
  const double xr = s[0], yr = s[1], c = std::cos(s[2]), sn = std::sin(s[2]), v = s[3];
  const double vxr = v * c - target.velocity.x();
  const double vyr = v * sn - target.velocity.y();
  BarrierTerms b;
  b.D = xr * vyr - yr * vxr;
  b.B = b.D * b.D;
  b.LfB = -2.0 * b.D * (xr * target.acceleration.y() - yr * target.acceleration.x());
  b.LgB = 2.0 * b.D * Eigen::Vector2d(xr * sn - yr * c, v * (xr * c + yr * sn));
  return b;
}

Eigen::Matrix<double, 6, 4> unicycle_observability_matrix(const Eigen::Vector4d& s,
                                                          const TargetState& target) {
  const double xr = s[0], yr = s[1], c = std::cos(s[2]), sn = std::sin(s[2]), v = s[3];
  const double vxr = v * c - target.velocity.x();
  const double vyr = v * sn - target.velocity.y();
  Eigen::Matrix<double, 6, 4> o = Eigen::Matrix<double, 6, 4>::Zero();
  o.row(0) << xr, yr, 0.0, 0.0;  // grad(range^2 / 2)
  o(1, 2) = 1.0;                 // grad(psi)
  o(2, 3) = 1.0;                 // grad(v)
  // grad(L_f h1) with L_f h1 = x_r v_xr + y_r v_yr; rows 5-6 (grad of L_f psi = u2 and
  // L_f v = u1) are zero.
  o.row(3) << vxr, vyr, v * (yr * c - xr * sn), xr * c + yr * sn;
  return o;
}

}  // namespace obs_track
