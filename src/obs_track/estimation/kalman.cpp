#include "obs_track/estimation/kalman.hpp"

#include <Eigen/Cholesky>

namespace obs_track {

void predict_covariance(Belief& b, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q) {
  b.covariance = F * b.covariance * F.transpose() + Q;
  b.covariance = 0.5 * (b.covariance + b.covariance.transpose()).eval();
}

void joseph_update(Belief& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                   const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd& P = b.covariance;
  const Eigen::MatrixXd PHt = P * H.transpose();
  const Eigen::MatrixXd S = H * PHt + R;
  // K = P H^T S^{-1}  <=>  S K^T = H P (S and P symmetric).
  const Eigen::MatrixXd K = S.ldlt().solve(PHt.transpose()).transpose();
  b.mean += K * innovation;
  const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(P.rows(), P.cols()) - K * H;
  b.covariance = IKH * P * IKH.transpose() + K * R * K.transpose();
  b.covariance = 0.5 * (b.covariance + b.covariance.transpose()).eval();
}

}  // namespace obs_track
