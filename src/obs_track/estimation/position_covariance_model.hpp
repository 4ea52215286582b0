#pragma once
// The covariance model (covariance_model.hpp) of an EKF on the horizontal position p alone,
// driven by a measured velocity (F = I; vehicles/glider/glider_ekf.hpp) and updated by the 3D range:
// no A term, P' = Q_c - rho P H^T H P with H = p^T / r the horizontal part of the range's
// gradient (r^2 = ||p||^2 + e^2, e the relative depth) and rho = R_c^{-1}, Q_c = qc I:
//   g = -trace(P),  g' = -trace(Q_c) + rho s,  s = ||P p||^2 / r^2.
// s depends on p, e and P, none of which the input reaches within one derivative, and s' on
// their rates p' = v_r, e' and P': g has relative degree 3 (the input enters through the
// relative acceleration a_r(u) in p'' and e''). g'' = rho s' and g''' = rho s'' are written out
// in the .cpp (product and quotient rules on w = P p, N = ||w||^2, M = r^2); s'' is affine in
// (p'', e''), so g''' = drift + weight . a_r. The relative velocity is taken as independent of
// the input (velocity_gain empty), as it is for the glider.

#include <Eigen/Core>

#include "obs_track/estimation/covariance_model.hpp"

namespace obs_track {

class PositionCovarianceModel final : public CovarianceModel {
 public:
  // process_var and range_var: the EKF's per-sample variances (each axis; the range).
  PositionCovarianceModel(double process_var, double range_var, double dt)
      : qc_(process_var / dt), rho_(1.0 / (range_var * dt)) {}
  TraceRates rates(const Feedback& feedback, const RelativeMotion& motion) const override;
  // At the relative position (x_r, y_r, e) and velocity and the 2x2 P: g, g', g'' and g'''
  // (as drift and weight) of g = -trace(P).
  TraceRates rates(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, const Eigen::Matrix2d& P) const;
  // P' (the model behind the derivatives, for tests).
  Eigen::Matrix2d covariance_rate(const Eigen::Vector3d& position, const Eigen::Matrix2d& P) const;

 private:
  double qc_;   // Q_c = qc I
  double rho_;  // R_c^{-1}
};

}  // namespace obs_track
