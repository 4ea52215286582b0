#pragma once
// The two EKF steps on a Gaussian belief (mean, covariance), free of any model.

#include <Eigen/Core>

namespace obs_track {

struct Belief {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

// P <- F P F^T + Q; the caller has already propagated the mean.
void predict_covariance(Belief& belief, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q);

// Measurement update in Joseph form, P <- (I - K H) P (I - K H)^T + K R K^T, which keeps P
// symmetric positive semi-definite under rounding; then symmetrised. The gain comes from an
// LDLT solve of the innovation covariance, never an explicit inverse.
void joseph_update(Belief& belief, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                   const Eigen::MatrixXd& R);

}  // namespace obs_track
