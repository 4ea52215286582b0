#pragma once
// The covariance model (covariance_model.hpp) of an EKF on s = [x_r, y_r, psi, V]: the
// horizontal relative position, heading and speed, with
//   x_r' = V cos psi - v_xta,  y_r' = V sin psi - v_yta,  psi' = E_psi . u,  V' = E_V . u
// (E the map from the input to the heading and speed rates: the unicycle's psi' = u2, V' = u1)
// and the range, heading and speed measured: H = [p_r^T / r, 0, 0; 0 0 1 0; 0 0 0 1]. The range
// is 2D, or 3D with the known relative depth e (r^2 = ||p_r||^2 + e^2, e from the relative
// motion, its rate e' = v_rz(u) possibly set by the input: an AUV's heave rate).
//
// A and H depend on the state, not on u, so g' = -trace(P'_pos) does not contain the input and
// g'' does, through psi', V' (and e'). g'' is computed exactly by forward-mode AutoDiff of
// phi(s, P) = trace(P'_pos) along (s', P'): one direction for the drift (s' at u = 0, and P')
// and one per input (its column of s'_u).

#include <Eigen/Core>

#include "obs_track/estimation/covariance_model.hpp"

namespace obs_track {

struct HeadingSpeedEkfModel {
  Eigen::Matrix4d Q;          // per-sample process noise of [x_r, y_r, psi, V]
  Eigen::Vector3d R;          // per-sample measurement variances of [range, psi, V]
  Eigen::MatrixXd input_map;  // 2 x m: rows psi' and V' per unit input
  int heading_index = 2;      // where psi and V are in the feedback state
  int speed_index = 3;
  bool range_3d = false;      // the range includes the relative depth (motion.position.z)
};

class HeadingSpeedCovarianceModel final : public CovarianceModel {
 public:
  HeadingSpeedCovarianceModel(const HeadingSpeedEkfModel& model, double dt);
  TraceRates rates(const Feedback& feedback, const RelativeMotion& motion) const override;
  // The same rates by Eigen's AutoDiff through the whole Riccati rate, as rates() computed them
  // before the hand-written rates replaced them: rates() must equal them to the bit (tests).
  TraceRates rates_autodiff(const Feedback& feedback, const RelativeMotion& motion) const;
  // P' of the Riccati equation at s = [x_r, y_r, psi, V] and relative depth e (for tests).
  Eigen::Matrix4d covariance_rate(const Eigen::Vector4d& s, const Eigen::Matrix4d& P, double depth = 0.0) const;

 private:
  HeadingSpeedEkfModel model_;
  Eigen::Matrix4d Qc_;
  Eigen::Vector3d Rc_inv_;  // diagonal of R_c^{-1}
};

}  // namespace obs_track
