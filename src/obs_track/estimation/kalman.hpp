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
// row had a reading: no update); whether the range row was rejected by the gate.
struct UpdateReport {
  double nis = 0.0;
  int dof = 0;
  bool rejected = false;
};

// How the range row (every estimator's first, estimation/estimator.hpp) enters an update.
struct RangeUpdate {
  bool fresh = true;  // the range channel carries a reading at this sample
  // The gate: a range whose squared normalised innovation z^2 = nu^2 / S exceeds it is left out
  // (0: no gate). The Huber threshold: beyond |z| = huber the range's variance is scaled by
  // |z| / huber, the Huber weight huber / |z| of an M-estimator's one reweighting step (0: none).
  double gate = 0.0;
  double huber = 0.0;
};

// joseph_update with the range row left out when it has no reading or the gate rejects it, its
// variance inflated beyond the Huber threshold, and the update's NIS. With every row and
// neither gate nor Huber it is joseph_update to the bit.
UpdateReport measurement_update(Belief& belief, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                                const Eigen::MatrixXd& R, const RangeUpdate& range);

// Both steps as Eigen's dynamic-size expressions, for any size. The functions above compute the
// estimators' sizes (4 states and 3 measurements, 2 and 1) on fixed-size arrays with the same
// arithmetic, bit for bit, and everything else here; tests compare the two.
namespace kalman_reference {
void predict_covariance(Belief& belief, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q);
void joseph_update(Belief& belief, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                   const Eigen::MatrixXd& R);
}  // namespace kalman_reference

}  // namespace obs_track
