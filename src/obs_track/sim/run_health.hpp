#pragma once
// Numerical health of one run, checked at every sample and recorded, never thrown: a run whose
// EKF covariance lost positive definiteness, whose barrier filter claimed a solution that
// violates its constraint, or whose glider rotation drifted off SO(3) still finishes, and the
// summary says so (health_* columns), so such a number is never mistaken for a clean one.

#include <Eigen/Core>

#include "obs_track/control/controller.hpp"

namespace obs_track {

// Tolerances of the checks, each far above rounding for this problem's sizes.
namespace health {
inline constexpr double kSymmetryTolerance = 1e-9;   // |P - P^T|max relative to |P|max
inline constexpr double kBarrierTolerance = 1e-6;    // residual / residual_scale at a solved step
inline constexpr double kRotationTolerance = 1e-6;   // |R^T R - I|max after one sample's integration
}  // namespace health

struct RunHealth {
  long covariance_failures = 0;            // samples at which P was not symmetric positive definite
  long first_covariance_failure_step = -1; // the first such sample's index (-1: none)
  long barrier_violations = 0;             // solved filter steps (inactive, active) with the constraint violated
  double barrier_residual_min = 0.0;       // the worst residual / residual_scale at a solved step (0: never negative)
  double rotation_drift_max = 0.0;         // max |R^T R - I| before each re-orthonormalisation

  bool ok() const {
    return covariance_failures == 0 && barrier_violations == 0 && rotation_drift_max <= health::kRotationTolerance;
  }
};

// True when P is finite, symmetric to kSymmetryTolerance and has a Cholesky factor.
bool symmetric_positive_definite(const Eigen::MatrixXd& P);

class HealthMonitor {
 public:
  // After the estimator's update at sample `step`.
  void check_covariance(const Eigen::MatrixXd& P, long step);
  // The safety filter's result at a sample; only a step it reports as solved is judged.
  void check_barrier(const FilterResult& result);
  // After a sample's integration, with the plant's rotation_drift().
  void check_rotation(double drift);

  const RunHealth& health() const { return health_; }

 private:
  RunHealth health_;
  long last_failed_step_ = -1;  // P is checked after the update and the predict: count a sample once
};

}  // namespace obs_track
