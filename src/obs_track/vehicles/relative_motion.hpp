#pragma once
// A vehicle's motion relative to its target at a sample, with exactly how the input enters it:
// the one thing the barriers (control/barriers/) know about a vehicle.
//
// Every barrier obs_track has is a function of the relative position and velocity (and, for
// `covariance`, of the estimator's covariance). Its derivatives therefore reach the input only
// through the relative velocity and acceleration, and a vehicle states both as exact functions
// of the input u held over the sample:
//
//   v_r(u) = velocity + velocity_gain u
//   a_r(u) = acceleration + acceleration_gain u + [u^T C_i u / 2]_i,  C_i = acceleration_curvature[i]
//
// - unicycle: velocity_gain = 0; a_r affine in (u1, u2) (no curvature);
// - glider: velocity_gain = 0; a_r linear in the buoyancy m0, free of the movable mass r_p1 and
//   quadratic in the tail angle delta (its drag), so C_i is nonzero only at (delta, delta);
// - a vehicle that commands a rate directly (an AUV's heave rate dz/dt) has velocity_gain != 0
//   in that component; its acceleration there is 0 while the input is held.
//
// Coordinates: x, y horizontal (the plane of the observability matrix O_p, paper Eq. 13-16),
// z the vehicle's depth minus the target's (0 for a planar vehicle).

#include <Eigen/Core>
#include <array>

namespace obs_track {

// 3 x m with its storage inside (m <= 8 inputs): the motion is computed at every control step,
// and so allocates nothing.
using MotionGain = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 8>;

struct RelativeMotion {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // tracker minus target, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // v_r at u = 0, m/s
  MotionGain velocity_gain;                                // 3 x m, dv_r/du; empty: 0 (no input moves v_r)
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // a_r at u = 0, m/s^2
  MotionGain acceleration_gain;                            // 3 x m, linear part of a_r in u
  // m x m each, or empty where a_r's component is affine in u.
  std::array<Eigen::MatrixXd, 3> acceleration_curvature;

  int inputs() const { return static_cast<int>(acceleration_gain.cols()); }
  bool velocity_depends_on_input() const { return velocity_gain.size() != 0 && !velocity_gain.isZero(0.0); }
  Eigen::Vector3d velocity_at(const Eigen::VectorXd& u) const {
    return velocity_gain.size() == 0 ? velocity : Eigen::Vector3d(velocity + velocity_gain * u);
  }
  Eigen::Vector3d acceleration_at(const Eigen::VectorXd& u) const {
    Eigen::Vector3d a = acceleration + acceleration_gain * u;
    for (int i = 0; i < 3; ++i)
      if (acceleration_curvature[static_cast<std::size_t>(i)].size() != 0)
        a[i] += 0.5 * u.dot(acceleration_curvature[static_cast<std::size_t>(i)] * u);
    return a;
  }
};

}  // namespace obs_track
