#pragma once
// The statistics of paper Tables I-III over one run (docs/model/scores.md, "Error metrics",
// "Observability score").

#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "obs_track/control/barriers/barrier_kind.hpp"
#include "obs_track/sim/run_record.hpp"

namespace obs_track {

// One barrier's statistics over a run: the minimum of its value h, the steps where h < 0
// although the filter reported the step feasible, the steps where h became negative right after
// a sample with h >= 0 where the barrier's own condition was met (the set was left: a failure of
// forward invariance, unlike a slow return into a set the run started outside of or was pushed
// out of while the condition could not be met), the largest slack a soft barrier used, and the
// samples where its condition was not met at the applied input (given up on an infeasible step,
// or a soft barrier's slack used). Columns barrier_<name>_{min, violated_steps, left_set_steps,
// slack_max, unmet_steps}.
struct BarrierStatistics {
  double min = 0, violated_steps = 0, left_set_steps = 0, slack_max = 0, unmet_steps = 0;
};

struct RunMetrics {
  double est_err_max_m = 0, est_err_mean_m = 0, est_err_min_m = 0;        // ||kappa_e||, posterior
  double track_err_max_m = 0, track_err_mean_m = 0, track_err_min_m = 0;  // ||tau_e||, true
  double obs_score_s = 0;        // trapezoid of C^{-1}(O_p) on the true state, s
  double filter_infeasible_steps = 0;
  double wall_time_s = 0;
  // Extra columns beyond the required ones (docs/model/settings.md, "Output files").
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
  // The second observability score and the EKF's own measure.
  double obs_score_gramian_s = 0;          // trapezoid of lambda_min/lambda_max of the empirical Gramian, s
  double ekf_pos_var_max_integral_m2s = 0; // trapezoid of lambda_max(P_pos), m^2 s
  // The least true distance to the target (the noise-free range: 3D for the glider, equal to
  // track_err_min_m for the unicycle): what min_range must keep.
  double range_min_m = 0;
  // Samples where an SLSQP polish of the CBF filter ended in an NLopt error (roundoff-limited or
  // a failure; FilterResult::solve): its point was not used, the filter fell back to a checked one.
  double filter_solver_errors = 0;
  // Per registered barrier (control/barriers/barrier_registry.hpp, indexed by BarrierKind):
  // the statistics of its value h over the run (BarrierStatistics); NaN for a barrier the run's
  // filter does not have.
  std::array<BarrierStatistics, kBarrierCount> barriers{};
  // Over the safety barriers (min_range, stopping_distance, backup_set, max_range; NaN without
  // one): samples where the least of their h was negative on the true state and on the filter's
  // state (the estimate under output feedback); and where the true range was below the largest
  // lower bound (NaN without a lower bound).
  double safety_true_negative_steps = 0, safety_filter_negative_steps = 0, range_below_bound_steps = 0;
  // Samples where the true range was above the least upper bound (max_range; NaN without one).
  double range_above_bound_steps = 0;
  // Numerical health (sim/run_health.hpp); a healthy run has 1, 0, -1, 0, 0 and a drift near 1e-10.
  double health_ok = 1;
  double health_covariance_failures = 0, health_first_covariance_failure_step = -1;
  double health_barrier_violations = 0, health_barrier_residual_min = 0;
  double health_rotation_drift_max = 0;
  // The ranging schedule and the estimator's consistency (docs/model/scores.md, "Consistency"):
  // the samples whose range reached the estimator; the mean NIS over the updates and the mean
  // NEES of the relative position (2 dof) and of the whole state (where the estimator names its
  // truth; NaN otherwise), each with the two-sided 95 % chi-square band of such a mean.
  double range_updates = 0;
  // The ranging link: pings sent, lost, off a multipath; and the ranges the gate rejected.
  double range_pings = 0, range_dropped = 0, range_outliers = 0, range_rejected = 0;
  // The communicated target's messages that arrived (target_link; every sample by default).
  double target_messages = 0;
  double nis_mean = 0, nis_band_low = 0, nis_band_high = 0;
  double nees_pos_mean = 0, nees_pos_band_low = 0, nees_pos_band_high = 0;
  double nees_mean = 0, nees_band_low = 0, nees_band_high = 0;
  // The target problem's (docs/model/target-localization.md): the mean of ||x_t - x_hat_t|| over
  // t >= scores.settle_time and its last value (NaN unless the target is estimated); the mean of
  // the nominal controller's tracking error over the same window (NaN for one without).
  double target_err_mean_m = 0, target_err_final_m = 0, pursuit_err_mean_m = 0;

  const BarrierStatistics& barrier(BarrierKind kind) const { return barriers[index_of(kind)]; }
  BarrierStatistics& barrier(BarrierKind kind) { return barriers[index_of(kind)]; }
};

// What a summary column is. Only clock columns differ between runs of the same scenario;
// everything else is bit-identical.
enum class ColumnKind {
  result,      // a statistic of the run: regression tests compare it with golden values
  clock,       // wall-clock time: differs from run to run
  diagnostic,  // how the run was computed (solver steps, health checks): asserted where it matters
};

// Name and place of every numeric summary column, in output order: a member of RunMetrics, or
// one statistic of one registered barrier (barrier >= 0).
struct MetricColumn {
  std::string name;
  double RunMetrics::*member = nullptr;
  ColumnKind kind = ColumnKind::result;
  int barrier = -1;                             // index_of(BarrierKind), or -1
  double BarrierStatistics::*statistic = nullptr;
  bool clock_dependent() const { return kind == ColumnKind::clock; }
  double of(const RunMetrics& m) const {
    return barrier >= 0 ? m.barriers[static_cast<std::size_t>(barrier)].*statistic : m.*member;
  }
};
const std::vector<MetricColumn>& metric_columns();

// The statistics accumulated sample by sample, as a run makes its rows: a run's memory then
// does not grow with its length. Every sum is taken in sample order with the same operations as
// over a stored record, so the result is bit-identical to compute_metrics on the same rows.
class MetricsAccumulator {
 public:
  // safety_distance, safety_max_distance: the safety barriers' lower and upper bounds on the true
  // range (NaN: none of that kind).
  // settle_time: the start of the after-convergence window (scores.settle_time).
  explicit MetricsAccumulator(const std::vector<std::string>& barrier_names,
                              double safety_distance = std::numeric_limits<double>::quiet_NaN(),
                              double safety_max_distance = std::numeric_limits<double>::quiet_NaN(),
                              double settle_time = 200.0);
  void add(const SampleRecord& sample);
  // The statistics of the samples so far, with the run's timings, solver and health figures.
  RunMetrics finish(const LoopTimings& timings, const IntegratorStats& integrator, const RunHealth& health) const;

 private:
  struct Stats {
    double max, min, sum = 0.0;
    Stats();
    void add(double x);
  };
  struct Trapezoid {
    double sum = 0.0, t = 0.0, y = 0.0;
  };
  // One barrier kind's summary (see add in metrics.cpp); index < 0: the run has none.
  struct BarrierState {
    int index = -1;
    double min, violated = 0, left_set = 0, slack_max = 0, unmet = 0;
    double previous_value = 0.0;
    bool previous_met = false;
    BarrierState();
  };
  static void add_point(Trapezoid& integral, double t, double y, bool first);

  RunMetrics m_;
  std::size_t count_ = 0;
  Stats est_, track_, range_;
  Trapezoid c_true_, c_est_, c_full_, c_gramian_, pos_var_max_;
  std::array<BarrierState, kBarrierCount> barriers_;  // by index_of(BarrierKind)
  double safety_distance_, safety_max_distance_;
  double safety_true_negative_ = 0, safety_filter_negative_ = 0, range_below_bound_ = 0, range_above_bound_ = 0;
  // A mean with the degrees of freedom of its terms (the chi-square band's).
  struct ChiSquareMean {
    double sum = 0.0, dof = 0.0;
    std::size_t count = 0;
    void add(double x, double d);
    void finish(double& mean, double& low, double& high) const;
  };
  double settle_time_;
  ChiSquareMean nis_, nees_pos_, nees_;
  Stats settled_target_, settled_pursuit_;
  std::size_t settled_count_ = 0;
  double range_updates_ = 0, last_target_err_ = 0;
  double range_pings_ = 0, range_dropped_ = 0, range_outliers_ = 0, range_rejected_ = 0, target_messages_ = 0;
};

// The statistics of a stored record (a MetricsAccumulator over its rows).
RunMetrics compute_metrics(const RunRecord& record);

// The promise behind exit 0: every result column is finite, except the columns of a barrier
// the run's filter does not have, which are NaN by design. The first column that breaks it
// ("obs_score_s is inf"), or nullopt.
std::optional<std::string> nonfinite_column(const RunMetrics& metrics, const std::vector<std::string>& barrier_names);
// Whether a column can be NaN in some run by design (a barrier's, a bound's, one of a quantity a
// run may not have): what a result file read back may hold there; every other column is finite.
bool column_may_be_nan(const MetricColumn& column);

// compute_metrics, then nonfinite_column: throws NonfiniteResult "non-finite result: COLUMN is
// VALUE (the scenario's values are beyond what the numerics can carry)" instead of returning
// such metrics, so a run that produced one fails (exit 3) with the reason.
class NonfiniteResult : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
RunMetrics checked_metrics(const RunRecord& record);
// The same check on metrics accumulated on line (a streamed run): throws NonfiniteResult.
void check_finite(const RunMetrics& metrics, const std::vector<std::string>& barrier_names);

// Trapezoidal integral of samples y at uniformly or non-uniformly spaced times t.
double trapezoid(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace obs_track
