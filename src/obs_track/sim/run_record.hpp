#pragma once
// What one run produces: a row per sample and the cost of each part of the loop.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "obs_track/control/controller.hpp"
#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/sim/run_health.hpp"

namespace obs_track {

struct SampleRecord {
  double t = 0.0;
  Eigen::VectorXd true_state;      // plant state (absolute position)
  Eigen::VectorXd derived;         // the vehicle's derived quantities of the true state
  Eigen::Vector2d target_position;
  Eigen::Vector2d true_relative;   // tau_e
  double true_range = 0.0;         // the noise-free range to the target (3D for the glider)
  Eigen::Vector2d true_relative_velocity;
  Eigen::VectorXd estimate;        // estimator's posterior mean after this sample's update
  Eigen::Vector2d estimated_relative;
  // ||kappa_e||: the estimate's error of the relative position (every file's est_err).
  double est_err() const { return (estimated_relative - true_relative).norm(); }
  Eigen::VectorXd measurement;     // with noise
  Eigen::VectorXd u_nominal;
  Eigen::VectorXd u;               // applied
  SolverReport nominal_solve;      // how the nominal controller's optimisation ended
  double barrier_true = 0.0;       // B = det(O_p)^2 on the true state
  double barrier_filter = 0.0;     // B as the filter saw it (0 without a filter)
  double filter_residual = 0.0;
  FilterStatus filter_status = FilterStatus::off;
  SolverReport filter_solve;       // how the filter's iterative solve ended (none: exact QPs only)
  double inv_cond_true = 0.0;      // C^{-1} of O_p (Eq. 15) on the true state
  double inv_cond_estimate = 0.0;  // the same on the estimated state
  double inv_cond_full = 0.0;      // C^{-1} of the vehicle's full observability matrix (Eq. 19)
  // The filter's per-barrier report (RunLabels::barrier_names order) and the two
  // observability scores beside the paper's.
  std::vector<BarrierReport> barriers;
  double ekf_pos_var_max = 0.0;    // lambda_max of the EKF's position covariance, m^2
  double gramian_inv_cond = 0.0;   // lambda_min / lambda_max of the empirical Gramian (sim/empirical_gramian.hpp)
  // The least safety barrier value h on the true state and on the filter's state
  // (SafetyFilter::safety_value; NaN without a safety barrier).
  double safety_true = 0.0;
  double safety_filter = 0.0;
  // The estimator's consistency and the target problem's errors (docs/model/scores.md).
  bool range_fresh = true;  // a range reached the estimator at this sample (the ranging link)
  int range_rejected = 0;   // ranges the gate rejected at this sample
  int target_messages = 1;  // the target's messages that arrived at this sample (target_link)
  bool ping_sent = true, ping_lost = false, ping_multipath = false;  // the link at this sample
  double nis = 0.0;         // the update's normalised innovation squared (NaN: no update)
  int nis_dof = 0;          // its degrees of freedom: the rows the update used
  double nees_position = 0.0;  // e^T P^-1 e of the relative position (2 dof)
  double nees = 0.0;        // of the estimator's whole state, where it names its truth (NaN otherwise)
  double target_err = 0.0;  // ||x_t - x_hat_t|| over the target's position and velocity (NaN: not estimated)
  double pursuit_err = 0.0; // the nominal controller's tracking error (NaN: it has none)
};

// Wall-clock seconds spent in each part of the loop, summed over the run.
struct LoopTimings {
  double integration = 0.0;
  double estimation = 0.0;  // EKF update + predict
  double nominal = 0.0;
  double filter = 0.0;
  // The whole run: set-up (settling the glider included), the loop, the Gramian score and the
  // statistics; not the sink's time (formatting and writing the timeseries is output).
  double total = 0.0;
};

struct RunLabels {
  std::string vehicle, controller, filter, feedback;
  std::vector<std::string> state_names, input_names, measurement_names, estimate_names, derived_names;
  std::vector<std::string> barrier_names;  // the filter's barriers (none without a filter)
  double safety_distance = std::numeric_limits<double>::quiet_NaN();      // SafetyFilter::safety_distance (NaN: no lower bound)
  double safety_max_distance = std::numeric_limits<double>::quiet_NaN();  // SafetyFilter::safety_max_distance (NaN: no upper bound)
  double settle_time = 200.0;  // s, scores.settle_time: the after-convergence window's start
  bool has_safety() const { return !std::isnan(safety_distance) || !std::isnan(safety_max_distance); }
};

struct RunRecord {
  RunLabels labels;
  std::vector<SampleRecord> samples;
  LoopTimings timings;
  IntegratorStats integrator;
  RunHealth health;
};

}  // namespace obs_track
