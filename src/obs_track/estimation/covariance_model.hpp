#pragma once
// What the `covariance` barrier (control/barriers/covariance_barrier.hpp) needs from an
// estimator: how the trace of its position covariance block evolves between samples, up to the
// derivative in which the input appears, along the vehicle's relative motion.
//
// Every model here follows the estimator's continuous-time Riccati equation
//   P' = A P + P A^T + Q_c - P H^T R_c^{-1} H P,   Q_c = Q / dt, R_c = R dt
// (the EKF's per-sample Q and R read as spectral densities), with A and H the Jacobians of the
// estimator's own model at its state. The models differ in what the estimator's state holds,
// hence in the relative degree:
// - heading_speed_covariance_model.hpp: an EKF on [x_r, y_r, heading, speed] whose heading and
//   speed rates the input sets directly (the unicycle; an AUV with a 3D range and known depth):
//   the input enters the second derivative;
// - position_covariance_model.hpp: an EKF on the horizontal position alone, driven by a
//   measured velocity (the glider): the input enters the third, through a_r(u).
//
// g = -trace(P_pos) is returned with its derivatives g^(k), k < r, and g^(r) as
// drift + gain . u + acceleration_weight . a_r(u) (the last turned into the input by
// control/barriers/motion_condition.hpp): exactly, no linearisation, for the model stated.

#include <Eigen/Core>
#include <array>

#include "obs_track/vehicles/relative_motion.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

struct TraceRates {
  int order = 0;                   // r, the relative degree (1 <= r <= 3)
  std::array<double, 3> g{};       // g, g', ..., g^(r-1)
  double drift = 0.0;              // g^(r) without its input terms
  // g^(r)'s direct part in u; fixed capacity (no allocation per sample), empty when none.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1> gain;
  Eigen::Vector3d acceleration_weight = Eigen::Vector3d::Zero();
};

class CovarianceModel {
 public:
  virtual ~CovarianceModel() = default;
  // At the feedback (its covariance is the estimator's, in the estimator's coordinates) and
  // the vehicle's relative motion there.
  virtual TraceRates rates(const Feedback& feedback, const RelativeMotion& motion) const = 0;
};

}  // namespace obs_track
