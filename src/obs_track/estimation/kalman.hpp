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

// What a measurement update did: the normalised innovation squared nu^T S^-1 nu of the rows it
// used (S = H P H^T + R before the update) and their number, its degrees of freedom (0 when no
// row had a reading: no update).
struct UpdateReport {
  double nis = 0.0;
  int dof = 0;
};

// joseph_update with the first row (every estimator's range, estimation/estimator.hpp) left out
// when `range_fresh` is false (the range channel has no new reading at this sample), and the
// update's NIS. With every row it is joseph_update to the bit.
UpdateReport measurement_update(Belief& belief, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                                const Eigen::MatrixXd& R, bool range_fresh);

// Both steps as Eigen's dynamic-size expressions, for any size. The functions above compute the
// estimators' sizes (4 states and 3 measurements, 2 and 1) on fixed-size arrays with the same
// arithmetic, bit for bit, and everything else here; tests compare the two.
namespace kalman_reference {
void predict_covariance(Belief& belief, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q);
void joseph_update(Belief& belief, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                   const Eigen::MatrixXd& R);
}  // namespace kalman_reference

}  // namespace obs_track
