#include "obs_track/sim/metrics.hpp"

#include <algorithm>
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
      {"wall_time_s", &RunMetrics::wall_time_s, true},
      {"obs_score_est_s", &RunMetrics::obs_score_est_s},
      {"obs_score_full_s", &RunMetrics::obs_score_full_s},
      {"filter_active_steps", &RunMetrics::filter_active_steps},
      {"integrator_steps", &RunMetrics::integrator_steps},
      {"controller_time_s", &RunMetrics::controller_time_s, true},
      {"controller_time_per_step_us", &RunMetrics::controller_time_per_step_us, true},
      {"nominal_solver_failures", &RunMetrics::nominal_solver_failures},
      {"nominal_solver_capped", &RunMetrics::nominal_solver_capped},
      {"nominal_evaluations_mean", &RunMetrics::nominal_evaluations_mean},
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

}  // namespace

RunMetrics compute_metrics(const RunRecord& record) {
  RunMetrics m;
  Stats est, track;
  std::vector<double> t, c_true, c_est, c_full;
  for (const SampleRecord& s : record.samples) {
    est.add((s.estimated_relative - s.true_relative).norm());
    track.add(s.true_relative.norm());
    t.push_back(s.t);
    c_true.push_back(s.inv_cond_true);
    c_est.push_back(s.inv_cond_estimate);
    c_full.push_back(s.inv_cond_full);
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
  m.obs_score_s = trapezoid(t, c_true);
  m.obs_score_est_s = trapezoid(t, c_est);
  m.obs_score_full_s = trapezoid(t, c_full);
  m.nominal_evaluations_mean /= n;
  m.wall_time_s = record.timings.total;
  m.controller_time_s = record.timings.nominal + record.timings.filter;
  m.controller_time_per_step_us = 1e6 * m.controller_time_s / n;
  m.integrator_steps = static_cast<double>(record.integrator.steps);
  return m;
}

}  // namespace obs_track
