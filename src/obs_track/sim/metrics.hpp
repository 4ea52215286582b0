#pragma once
// The statistics of paper Tables I-III over one run (SCENARIOS.md §1 "error statistics",
// "observability score").

#include <string>
#include <vector>

#include "obs_track/sim/run_record.hpp"

namespace obs_track {

struct RunMetrics {
  double est_err_max_m = 0, est_err_mean_m = 0, est_err_min_m = 0;        // ||kappa_e||, posterior
  double track_err_max_m = 0, track_err_mean_m = 0, track_err_min_m = 0;  // ||tau_e||, true
  double obs_score_s = 0;        // trapezoid of C^{-1}(O_p) on the true state, s
  double filter_infeasible_steps = 0;
  double wall_time_s = 0;
  // Extra columns beyond SCENARIOS.md §3's required ones.
  double obs_score_est_s = 0;    // the same on the estimated state
  double obs_score_full_s = 0;   // with the full observability matrix (Eq. 19)
  double filter_active_steps = 0;
  double integrator_steps = 0;
  // Numerical health (sim/run_health.hpp); a healthy run has 1, 0, -1, 0, 0 and a drift near 1e-10.
  double health_ok = 1;
  double health_covariance_failures = 0, health_first_covariance_failure_step = -1;
  double health_barrier_violations = 0, health_barrier_residual_min = 0;
  double health_rotation_drift_max = 0;
};

// Name and member of every numeric summary column, in output order.
struct MetricColumn {
  const char* name;
  double RunMetrics::*member;
};
const std::vector<MetricColumn>& metric_columns();

RunMetrics compute_metrics(const RunRecord& record);

// Trapezoidal integral of samples y at uniformly or non-uniformly spaced times t.
double trapezoid(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace obs_track
