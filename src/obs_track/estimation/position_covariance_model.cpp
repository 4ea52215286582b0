#include "obs_track/estimation/position_covariance_model.hpp"

#include <stdexcept>

namespace obs_track {

Eigen::Matrix2d PositionCovarianceModel::covariance_rate(const Eigen::Vector3d& position, const Eigen::Matrix2d& P) const {
  const Eigen::Vector2d w = P * position.head<2>();
  const double M = position.squaredNorm();
  Eigen::Matrix2d out = qc_ * Eigen::Matrix2d::Identity();
  if (M > 0.0) out -= rho_ * w * w.transpose() / M;
  return out;
}

TraceRates PositionCovarianceModel::rates(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                          const Eigen::Matrix2d& P) const {
  TraceRates out;
  out.order = 3;
  out.g[0] = -P.trace();
  const Eigen::Vector2d p = position.head<2>(), v = velocity.head<2>();
  const double e = position.z(), ve = velocity.z();
  const double M = position.squaredNorm();
  if (M <= 0.0) {
    out.g[1] = -2.0 * qc_;
    return out;
  }
  // w = P p, M = r^2, N = ||w||^2 and P with their rates; the second rates without the input's
  // part (the terms in a_r, collected in the weight below).
  const Eigen::Vector2d w = P * p;
  const double N = w.squaredNorm();
  const Eigen::Matrix2d P1 = covariance_rate(position, P);
  const Eigen::Vector2d w1 = P1 * p + P * v;
  const double M1 = 2.0 * p.dot(v) + 2.0 * e * ve;
  const double N1 = 2.0 * w.dot(w1);
  const Eigen::Matrix2d P2 =
      -rho_ * (w1 * w.transpose() + w * w1.transpose()) / M + rho_ * (M1 / (M * M)) * w * w.transpose();
  const Eigen::Vector2d w2 = P2 * p + 2.0 * P1 * v;              // + P a
  const double M2 = 2.0 * v.squaredNorm() + 2.0 * ve * ve;       // + 2 p . a + 2 e a_e
  const double N2 = 2.0 * w1.squaredNorm() + 2.0 * w.dot(w2);    // + 2 w . P a
  const double s1 = N1 / M - N * M1 / (M * M);
  const double s2 = N2 / M - 2.0 * N1 * M1 / (M * M) - N * M2 / (M * M) + 2.0 * N * M1 * M1 / (M * M * M);
  out.g[1] = -2.0 * qc_ + rho_ * N / M;
  out.g[2] = rho_ * s1;
  out.drift = rho_ * s2;
  const Eigen::Vector2d g = 2.0 * (P * w) / M - (2.0 * N / (M * M)) * p;
  out.acceleration_weight = rho_ * Eigen::Vector3d(g.x(), g.y(), -2.0 * N * e / (M * M));
  return out;
}

TraceRates PositionCovarianceModel::rates(const Feedback& fb, const RelativeMotion& motion) const {
  if (motion.velocity_depends_on_input())
    throw std::runtime_error(
        "covariance barrier: the position-only covariance model needs a relative velocity the input does not move");
  return rates(motion.position, motion.velocity, fb.covariance.topLeftCorner<2, 2>());
}

}  // namespace obs_track
