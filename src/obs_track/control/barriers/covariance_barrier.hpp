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

// The same barrier for the glider, whose EKF estimates the horizontal position p only
// (estimation/glider_ekf.hpp: F = I, the measured velocity drives it). Its Riccati equation has
// no A term, P' = Q_c - rho P H^T H P with H = p^T / r the horizontal part of the 3D range's
// gradient (r^2 = ||p||^2 + e^2, e the depth below the target) and rho = R_c^{-1}:
//   h = c_max - trace(P),  h' = -trace(Q_c) + rho s,  s = ||P p||^2 / r^2.
// s depends on p, e and P, none of which the input reaches within one derivative, and s' on
// their rates p' = v_r, e' and P': h has relative degree 3 (the input enters through the
// relative acceleration a_r(u) in p'' and e'', control/barriers/glider_relative_motion.hpp).
// h'' = rho s' and h''' = rho s'' are written out in the .cpp (product and quotient rules on
// w = P p, N = ||w||^2, M = r^2); s'' is affine in (p'', e''). The condition is the
// exponential CBF with a triple pole at -lambda (`rate`):
//   h''' + 3 lambda h'' + 3 lambda^2 h' + lambda^3 h >= 0.
struct GliderCovarianceRates {
  double h = 0.0, h_dot = 0.0, h_ddot = 0.0;
  double h_dddot_drift = 0.0;                               // h''' at a_r = 0
  Eigen::Vector3d h_dddot_weight = Eigen::Vector3d::Zero();  // h''' = drift + weight . a_r
};

class GliderCovarianceBarrier final : public Barrier {
 public:
  GliderCovarianceBarrier(const GliderParams& model, const GliderEkfParams& ekf, double dt, double trace_max,
                          double rate, BarrierSoftness softness);
  const char* name() const override { return "covariance"; }
  BarrierCondition condition(const Feedback& feedback) const override;

  // At the relative position (x_r, y_r, e) and velocity (v_xr, v_yr, e') and the 2x2 P.
  GliderCovarianceRates rates(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                              const Eigen::Matrix2d& covariance) const;
  // P' (the model behind the derivatives, for tests).
  Eigen::Matrix2d covariance_rate(const Eigen::Vector3d& position, const Eigen::Matrix2d& covariance) const;

 private:
  GliderParams model_;
  double qc_;   // Q_c = qc I
  double rho_;  // R_c^{-1}
  double trace_max_;
  double rate_;
};

}  // namespace obs_track
