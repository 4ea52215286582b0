#pragma once
// A barrier on the EKF's error covariance (the paper's future work): keep the position block
// bounded, h = c_max - trace(P_pos) >= 0.
//
// Choice: the trace rather than lambda_max. Both bound the same thing (lambda_max <= trace <=
// 2 lambda_max for the 2x2 block), but the trace is smooth everywhere while lambda_max has a
// kink where the two eigenvalues meet, which an orbiting tracker crosses; a barrier needs
// the derivative.
//
// Dynamics. Between samples the EKF's covariance follows the continuous-time Riccati
// equation of the unicycle's relative dynamics x' = f(x, u) = [v cos psi - v_xta,
// v sin psi - v_yta, u2, u1] with the range, heading and speed measured:
//   P' = A P + P A^T + Q_c - P H^T R_c^{-1} H P,   A = df/dx, H = dh/dx,
// with Q_c = Q / dt and R_c = R dt (the EKF's per-sample Q and R as spectral densities).
// The measurement term depends on the state through H (the line of sight p_r / ||p_r||), A
// through psi and v; neither depends on u, so h' = -trace(P'_pos) does not contain the input
// and h has relative degree 2: the input enters h'' through psi' = u2 and v' = u1 (and, via the
// state, the line of sight). h'' is computed exactly by forward-mode AutoDiff of
// phi(x, P) = trace(P'_pos) along (x', P'): one direction for the drift (f at u = 0 and P')
// and one per input (the columns of g). The condition is the exponential CBF
//   h'' + 2 lambda h' + lambda^2 h >= 0.
// When the initial covariance already violates the bound, the condition pulls h back toward
// it at that rate.

#include <Eigen/Core>

#include "obs_track/control/barrier.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

// h, h' and h'' = drift + gain . u of h = c_max - trace(P_pos) for the unicycle EKF's state
// [x_r, y_r, psi, v] and covariance P (4x4).
struct CovarianceRates {
  double h = 0.0;
  double h_dot = 0.0;
  double h_ddot_drift = 0.0;
  Eigen::Vector2d h_ddot_gain = Eigen::Vector2d::Zero();
};

class UnicycleCovarianceBarrier final : public Barrier {
 public:
  UnicycleCovarianceBarrier(const EkfParams& ekf, double dt, double trace_max, double rate, BarrierSoftness softness);
  const char* name() const override { return "covariance"; }
  BarrierCondition condition(const Feedback& feedback) const override;

  CovarianceRates rates(const Eigen::Vector4d& relative_state, const Eigen::Matrix4d& covariance,
                        const TargetState& target) const;
  // P' of the continuous-time Riccati equation (the model behind the derivative, for tests).
  Eigen::Matrix4d covariance_rate(const Eigen::Vector4d& relative_state, const Eigen::Matrix4d& covariance) const;

 private:
  Eigen::Matrix4d Qc_;
  Eigen::Vector3d Rc_inv_;  // diagonal of R_c^{-1}
  double trace_max_;
  double rate_;
};

}  // namespace obs_track
