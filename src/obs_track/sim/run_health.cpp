#include "obs_track/sim/run_health.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

bool eigen_llt_succeeds(const Eigen::MatrixXd& P) { return Eigen::LLT<Eigen::MatrixXd>(P).info() == Eigen::Success; }

// The verdict of Eigen's Cholesky factorisation of an N x N matrix (N = 2 or 4: the estimators'
// covariances, checked twice a sample), at a fraction of the cost of Eigen's dynamic-size LLT and
// its allocation. The factorisation here sums in another order, so its pivots can differ from
// Eigen's by rounding: where each pivot exceeds 1e-6 of its diagonal entry both are positive (the
// leading blocks are then conditioned well enough that rounding moves a pivot by ~1e-12 of its
// diagonal entry), and P is positive definite; anywhere nearer to 0, Eigen decides.
template <int N>
bool clearly_positive_definite(const Eigen::MatrixXd& P) {
  double l[N][N];
  for (int j = 0; j < N; ++j) {
    double d = P(j, j);
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > 1e-6 * P(j, j))) return false;
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      double s = P(i, j);
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s / l[j][j];
    }
  }
  return true;
}

}  // namespace

bool symmetric_positive_definite(const Eigen::MatrixXd& P) {
  if (P.rows() != P.cols() || !P.allFinite()) return false;
  // Both maxima are exact (no sum), whatever the order of the scan.
  const double size = P.cwiseAbs().maxCoeff();
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > health::kSymmetryTolerance * size) return false;
  // LLT reads the lower triangle only: with symmetry checked above, success means P > 0.
  if (P.rows() == 4 && clearly_positive_definite<4>(P)) return true;
  if (P.rows() == 2 && clearly_positive_definite<2>(P)) return true;
  return eigen_llt_succeeds(P);
}

void HealthMonitor::check_covariance(const Eigen::MatrixXd& P, long step) {
  if (symmetric_positive_definite(P) || step == last_failed_step_) return;
  last_failed_step_ = step;
  if (health_.covariance_failures++ == 0) health_.first_covariance_failure_step = step;
}

void HealthMonitor::check_barrier(const FilterResult& r) {
  if (r.status != FilterStatus::inactive && r.status != FilterStatus::active) return;
  const double relative =
      r.hard_relative_residual ? *r.hard_relative_residual : r.residual / std::max(r.residual_scale, 1e-300);
  // NaN compares false everywhere: count it as a violation explicitly.
  if (std::isnan(relative) || relative < -health::kBarrierTolerance) ++health_.barrier_violations;
  health_.barrier_residual_min = std::min(health_.barrier_residual_min, relative);
}

void HealthMonitor::check_rotation(double drift) {
  if (std::isnan(drift) || drift > health_.rotation_drift_max) health_.rotation_drift_max = drift;
}

}  // namespace obs_track
