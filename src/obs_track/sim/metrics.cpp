#include "obs_track/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace obs_track {

const std::vector<MetricColumn>& metric_columns() {
  static const std::vector<MetricColumn> columns{
      {"est_err_max_m", &RunMetrics::est_err_max_m},
      {"est_err_mean_m", &RunMetrics::est_err_mean_m},
      {"est_err_min_m", &RunMetrics::est_err_min_m},
      {"track_err_max_m", &RunMetrics::track_err_max_m},
      {"track_err_mean_m", &RunMetrics::track_err_mean_m},
      {"track_err_min_m", &RunMetrics::track_err_min_m},
      {"obs_score_s", &RunMetrics::obs_score_s},
      {"filter_infeasible_steps", &RunMetrics::filter_infeasible_steps},
      {"wall_time_s", &RunMetrics::wall_time_s, ColumnKind::clock},
      {"obs_score_est_s", &RunMetrics::obs_score_est_s},
      {"obs_score_full_s", &RunMetrics::obs_score_full_s},
      {"filter_active_steps", &RunMetrics::filter_active_steps},
      {"integrator_steps", &RunMetrics::integrator_steps, ColumnKind::diagnostic},
      {"controller_time_s", &RunMetrics::controller_time_s, ColumnKind::clock},
      {"controller_time_per_step_us", &RunMetrics::controller_time_per_step_us, ColumnKind::clock},
      {"nominal_solver_failures", &RunMetrics::nominal_solver_failures},
      {"nominal_solver_capped", &RunMetrics::nominal_solver_capped},
      {"nominal_evaluations_mean", &RunMetrics::nominal_evaluations_mean},
      // Issue 7: second scores and barriers.
      {"obs_score_gramian_s", &RunMetrics::obs_score_gramian_s},
      {"ekf_pos_var_max_integral_m2s", &RunMetrics::ekf_pos_var_max_integral_m2s},
      {"barrier_det_op_min", &RunMetrics::barrier_det_op_min},
      {"barrier_det_op_violated_steps", &RunMetrics::barrier_det_op_violated_steps},
      {"barrier_det_op_left_set_steps", &RunMetrics::barrier_det_op_left_set_steps},
      {"barrier_det_op_slack_max", &RunMetrics::barrier_det_op_slack_max},
      {"barrier_det_op_unmet_steps", &RunMetrics::barrier_det_op_unmet_steps},
      {"barrier_inverse_condition_min", &RunMetrics::barrier_inverse_condition_min},
      {"barrier_inverse_condition_violated_steps", &RunMetrics::barrier_inverse_condition_violated_steps},
      {"barrier_inverse_condition_left_set_steps", &RunMetrics::barrier_inverse_condition_left_set_steps},
      {"barrier_inverse_condition_slack_max", &RunMetrics::barrier_inverse_condition_slack_max},
      {"barrier_inverse_condition_unmet_steps", &RunMetrics::barrier_inverse_condition_unmet_steps},
      {"barrier_covariance_min", &RunMetrics::barrier_covariance_min},
      {"barrier_covariance_violated_steps", &RunMetrics::barrier_covariance_violated_steps},
      {"barrier_covariance_left_set_steps", &RunMetrics::barrier_covariance_left_set_steps},
      {"barrier_covariance_slack_max", &RunMetrics::barrier_covariance_slack_max},
      {"barrier_covariance_unmet_steps", &RunMetrics::barrier_covariance_unmet_steps},
      {"barrier_min_range_min", &RunMetrics::barrier_min_range_min},
      {"barrier_min_range_violated_steps", &RunMetrics::barrier_min_range_violated_steps},
      {"barrier_min_range_left_set_steps", &RunMetrics::barrier_min_range_left_set_steps},
      {"barrier_min_range_slack_max", &RunMetrics::barrier_min_range_slack_max},
      {"barrier_min_range_unmet_steps", &RunMetrics::barrier_min_range_unmet_steps},
      {"range_min_m", &RunMetrics::range_min_m},
      {"health_ok", &RunMetrics::health_ok, ColumnKind::diagnostic},
      {"health_covariance_failures", &RunMetrics::health_covariance_failures, ColumnKind::diagnostic},
      {"health_first_covariance_failure_step", &RunMetrics::health_first_covariance_failure_step, ColumnKind::diagnostic},
      {"health_barrier_violations", &RunMetrics::health_barrier_violations, ColumnKind::diagnostic},
      {"health_barrier_residual_min", &RunMetrics::health_barrier_residual_min, ColumnKind::diagnostic},
      {"health_rotation_drift_max", &RunMetrics::health_rotation_drift_max, ColumnKind::diagnostic},
  };
  return columns;
}

double trapezoid(const std::vector<double>& t, const std::vector<double>& y) {
  double sum = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) sum += 0.5 * (t[i] - t[i - 1]) * (y[i] + y[i - 1]);
  return sum;
}

namespace {

struct Stats {
  double max = -std::numeric_limits<double>::infinity();
  double min = std::numeric_limits<double>::infinity();
  double sum = 0.0;
  void add(double x) {
    max = std::max(max, x);
    min = std::min(min, x);
    sum += x;
  }
};

struct BarrierSummary {
  double min = 0, violated = 0, left_set = 0, slack_max = 0, unmet = 0;
};

// The summary of one barrier kind over the run: NaN in all when the run has no such barrier.
// A step counts as violated when h < 0 although the filter found the QP feasible; as leaving the
// set when h turned negative right after a sample with h >= 0 where the barrier's own condition
// was met (with several barriers, a step can be infeasible for another barrier while this one's
// condition holds); as unmet when the barrier's condition was not met at the applied input.
void summarise_barrier(const RunRecord& record, const char* name, BarrierSummary& out) {
  const auto& names = record.labels.barrier_names;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    out.min = out.violated = out.left_set = out.slack_max = out.unmet = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const std::size_t j = static_cast<std::size_t>(it - names.begin());
  out.min = std::numeric_limits<double>::infinity();
  out.violated = out.left_set = out.slack_max = out.unmet = 0.0;
  for (std::size_t k = 0; k < record.samples.size(); ++k) {
    const SampleRecord& s = record.samples[k];
    const BarrierReport& b = s.barriers[j];
    out.min = std::min(out.min, b.value);
    if (b.value < 0.0 && s.filter_status != FilterStatus::infeasible) out.violated += 1;
    if (!b.met) out.unmet += 1;
    if (k > 0) {
      const BarrierReport& before = record.samples[k - 1].barriers[j];
      if (b.value < 0.0 && before.value >= 0.0 && before.met) out.left_set += 1;
    }
    out.slack_max = std::max(out.slack_max, b.slack);
  }
}


}  // namespace

RunMetrics compute_metrics(const RunRecord& record) {
  RunMetrics m;
  Stats est, track, range;
  std::vector<double> t, c_true, c_est, c_full, c_gramian, pos_var_max;
  for (const SampleRecord& s : record.samples) {
    est.add((s.estimated_relative - s.true_relative).norm());
    track.add(s.true_relative.norm());
    range.add(s.true_range);
    t.push_back(s.t);
    c_true.push_back(s.inv_cond_true);
    c_est.push_back(s.inv_cond_estimate);
    c_full.push_back(s.inv_cond_full);
    c_gramian.push_back(s.gramian_inv_cond);
    pos_var_max.push_back(s.ekf_pos_var_max);
    if (s.filter_status == FilterStatus::infeasible) m.filter_infeasible_steps += 1;
    if (s.filter_status == FilterStatus::active) m.filter_active_steps += 1;
    if (s.nominal_solve.status == SolverStatus::failed) m.nominal_solver_failures += 1;
    if (s.nominal_solve.status == SolverStatus::max_evaluations) m.nominal_solver_capped += 1;
    m.nominal_evaluations_mean += s.nominal_solve.evaluations;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, record.samples.size()));
  m.est_err_max_m = est.max;
  m.est_err_mean_m = est.sum / n;
  m.est_err_min_m = est.min;
  m.track_err_max_m = track.max;
  m.track_err_mean_m = track.sum / n;
  m.track_err_min_m = track.min;
  m.range_min_m = range.min;
  m.obs_score_s = trapezoid(t, c_true);
  m.obs_score_est_s = trapezoid(t, c_est);
  m.obs_score_full_s = trapezoid(t, c_full);
  m.nominal_evaluations_mean /= n;
  m.wall_time_s = record.timings.total;
  m.controller_time_s = record.timings.nominal + record.timings.filter;
  m.controller_time_per_step_us = 1e6 * m.controller_time_s / n;
  m.integrator_steps = static_cast<double>(record.integrator.steps);
  m.obs_score_gramian_s = trapezoid(t, c_gramian);
  m.ekf_pos_var_max_integral_m2s = trapezoid(t, pos_var_max);
  auto barrier = [&](const char* name, double& min, double& violated, double& left_set, double& slack_max,
                     double& unmet) {
    BarrierSummary b;
    summarise_barrier(record, name, b);
    min = b.min;
    violated = b.violated;
    left_set = b.left_set;
    slack_max = b.slack_max;
    unmet = b.unmet;
  };
  barrier("det_op", m.barrier_det_op_min, m.barrier_det_op_violated_steps, m.barrier_det_op_left_set_steps,
          m.barrier_det_op_slack_max, m.barrier_det_op_unmet_steps);
  barrier("inverse_condition", m.barrier_inverse_condition_min, m.barrier_inverse_condition_violated_steps,
          m.barrier_inverse_condition_left_set_steps, m.barrier_inverse_condition_slack_max,
          m.barrier_inverse_condition_unmet_steps);
  barrier("covariance", m.barrier_covariance_min, m.barrier_covariance_violated_steps,
          m.barrier_covariance_left_set_steps, m.barrier_covariance_slack_max, m.barrier_covariance_unmet_steps);
  barrier("min_range", m.barrier_min_range_min, m.barrier_min_range_violated_steps, m.barrier_min_range_left_set_steps,
          m.barrier_min_range_slack_max, m.barrier_min_range_unmet_steps);
  const RunHealth& h = record.health;
  m.health_ok = h.ok() ? 1.0 : 0.0;
  m.health_covariance_failures = static_cast<double>(h.covariance_failures);
  m.health_first_covariance_failure_step = static_cast<double>(h.first_covariance_failure_step);
  m.health_barrier_violations = static_cast<double>(h.barrier_violations);
  m.health_barrier_residual_min = h.barrier_residual_min;
  m.health_rotation_drift_max = h.rotation_drift_max;
  return m;
}

std::optional<std::string> nonfinite_column(const RunMetrics& metrics, const RunRecord& record) {
  const auto& present = record.labels.barrier_names;
  auto absent_barrier_column = [&](const std::string& column) {
    if (!column.starts_with("barrier_")) return false;
    for (const char* kind : {"det_op", "inverse_condition", "covariance", "min_range"}) {
      if (!column.starts_with(std::string("barrier_") + kind + "_")) continue;
      return std::find(present.begin(), present.end(), kind) == present.end();
    }
    return false;
  };
  for (const MetricColumn& c : metric_columns()) {
    const double v = metrics.*(c.member);
    if (std::isfinite(v) || (std::isnan(v) && absent_barrier_column(c.name))) continue;
    return std::string(c.name) + " is " + (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
  }
  return std::nullopt;
}

RunMetrics checked_metrics(const RunRecord& record) {
  RunMetrics metrics = compute_metrics(record);
  if (const std::optional<std::string> column = nonfinite_column(metrics, record)) {
    throw NonfiniteResult("non-finite result: " + *column +
                          " (the scenario's values are beyond what the numerics can carry; exit 0 promises finite "
                          "results)");
  }
  return metrics;
}

}  // namespace obs_track
