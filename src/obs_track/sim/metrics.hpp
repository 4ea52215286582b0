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
  // The controller chain's cost (nominal + filter), wall clock measured around it alone: the
  // paper's Table III run-time comparison without the plant and the EKF.
  double controller_time_s = 0;
  double controller_time_per_step_us = 0;
  // The nominal controller's optimisation (observability MPC; 0 for the others).
  double nominal_solver_failures = 0;      // samples where NLopt failed (the warm start was used)
  double nominal_solver_capped = 0;        // samples stopped at max_evaluations
  double nominal_evaluations_mean = 0;     // objective evaluations per sample
};

// Name and member of every numeric summary column, in output order. Clock-dependent columns
// differ between runs of the same scenario; everything else is bit-identical.
struct MetricColumn {
  const char* name;
  double RunMetrics::*member;
  bool clock_dependent = false;
};
const std::vector<MetricColumn>& metric_columns();

RunMetrics compute_metrics(const RunRecord& record);

// Trapezoidal integral of samples y at uniformly or non-uniformly spaced times t.
double trapezoid(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace obs_track
