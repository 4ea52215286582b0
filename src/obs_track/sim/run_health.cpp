#include "obs_track/sim/run_health.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace obs_track {

bool symmetric_positive_definite(const Eigen::MatrixXd& P) {
  if (P.rows() != P.cols() || !P.allFinite()) return false;
  const double size = P.cwiseAbs().maxCoeff();
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > health::kSymmetryTolerance * size) return false;
  // LLT reads the lower triangle only: with symmetry checked above, success means P > 0.
  return Eigen::LLT<Eigen::MatrixXd>(P).info() == Eigen::Success;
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
