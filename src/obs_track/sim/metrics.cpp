#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/sim/metrics.hpp"

#include "obs_track/math/chi_square.hpp"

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
      {"obs_score_gramian_s", &RunMetrics::obs_score_gramian_s},
      {"ekf_pos_var_max_integral_m2s", &RunMetrics::ekf_pos_var_max_integral_m2s},
      {"range_min_m", &RunMetrics::range_min_m},
  };
  // Five columns per registered barrier, in the registry's order (BarrierStatistics).
  static const std::vector<MetricColumn> after_barriers{
      {"safety_true_negative_steps", &RunMetrics::safety_true_negative_steps},
      {"safety_filter_negative_steps", &RunMetrics::safety_filter_negative_steps},
      {"range_below_bound_steps", &RunMetrics::range_below_bound_steps},
      {"range_above_bound_steps", &RunMetrics::range_above_bound_steps},
      {"filter_solver_errors", &RunMetrics::filter_solver_errors},
      {"health_ok", &RunMetrics::health_ok, ColumnKind::diagnostic},
      {"health_covariance_failures", &RunMetrics::health_covariance_failures, ColumnKind::diagnostic},
      {"health_first_covariance_failure_step", &RunMetrics::health_first_covariance_failure_step, ColumnKind::diagnostic},
      {"health_barrier_violations", &RunMetrics::health_barrier_violations, ColumnKind::diagnostic},
      {"health_barrier_residual_min", &RunMetrics::health_barrier_residual_min, ColumnKind::diagnostic},
      {"health_rotation_drift_max", &RunMetrics::health_rotation_drift_max, ColumnKind::diagnostic},
      {"range_updates", &RunMetrics::range_updates},
      {"range_pings", &RunMetrics::range_pings},
      {"range_dropped", &RunMetrics::range_dropped},
      {"range_outliers", &RunMetrics::range_outliers},
      {"range_rejected", &RunMetrics::range_rejected},
      {"target_messages", &RunMetrics::target_messages},
      {"nis_mean", &RunMetrics::nis_mean},
      {"nis_band_low", &RunMetrics::nis_band_low},
      {"nis_band_high", &RunMetrics::nis_band_high},
      {"nees_pos_mean", &RunMetrics::nees_pos_mean},
      {"nees_pos_band_low", &RunMetrics::nees_pos_band_low},
      {"nees_pos_band_high", &RunMetrics::nees_pos_band_high},
      {"nees_mean", &RunMetrics::nees_mean},
      {"nees_band_low", &RunMetrics::nees_band_low},
      {"nees_band_high", &RunMetrics::nees_band_high},
      {"target_err_mean_m", &RunMetrics::target_err_mean_m},
      {"target_err_final_m", &RunMetrics::target_err_final_m},
      {"pursuit_err_mean_m", &RunMetrics::pursuit_err_mean_m},
  };
  static const std::vector<MetricColumn> all = [] {
    std::vector<MetricColumn> out = columns;
    const std::pair<const char*, double BarrierStatistics::*> statistics[] = {
        {"min", &BarrierStatistics::min},
        {"violated_steps", &BarrierStatistics::violated_steps},
        {"left_set_steps", &BarrierStatistics::left_set_steps},
        {"slack_max", &BarrierStatistics::slack_max},
        {"unmet_steps", &BarrierStatistics::unmet_steps},
    };
    for (const BarrierKind kind : kBarrierKinds)
      for (const auto& [suffix, statistic] : statistics) {
        MetricColumn c;
        c.name = std::string("barrier_") + to_string(kind) + "_" + suffix;
        c.barrier = static_cast<int>(index_of(kind));
        c.statistic = statistic;
        out.push_back(c);
      }
    out.insert(out.end(), after_barriers.begin(), after_barriers.end());
    return out;
  }();
  return all;
}

double trapezoid(const std::vector<double>& t, const std::vector<double>& y) {
  double sum = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) sum += 0.5 * (t[i] - t[i - 1]) * (y[i] + y[i - 1]);
  return sum;
}

MetricsAccumulator::Stats::Stats()
    : max(-std::numeric_limits<double>::infinity()), min(std::numeric_limits<double>::infinity()) {}

void MetricsAccumulator::Stats::add(double x) {
  max = std::max(max, x);
  min = std::min(min, x);
  sum += x;
}

MetricsAccumulator::BarrierState::BarrierState() : min(std::numeric_limits<double>::infinity()) {}

void MetricsAccumulator::ChiSquareMean::add(double x, double d) {
  if (std::isnan(x) || d <= 0.0) return;
  sum += x;
  dof += d;
  ++count;
}

// The mean of N draws whose degrees of freedom sum to D: N mean ~ chi-square(D) when the draws
// are independent and the filter consistent, so its band is [q(0.025, D), q(0.975, D)] / N.
void MetricsAccumulator::ChiSquareMean::finish(double& mean, double& low, double& high) const {
  if (count == 0) {
    mean = low = high = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double n = static_cast<double>(count);
  mean = sum / n;
  low = chi_square_quantile(0.025, dof) / n;
  high = chi_square_quantile(0.975, dof) / n;
}

MetricsAccumulator::MetricsAccumulator(const std::vector<std::string>& names, double safety_distance,
                                       double safety_max_distance, double settle_time)
    : safety_distance_(safety_distance), safety_max_distance_(safety_max_distance), settle_time_(settle_time) {
  for (const BarrierKind kind : kBarrierKinds) {
    const auto it = std::find(names.begin(), names.end(), to_string(kind));
    if (it != names.end()) barriers_[index_of(kind)].index = static_cast<int>(it - names.begin());
  }
}

// The trapezoid rule, one point at a time: the same sum, in the same order, as trapezoid().
void MetricsAccumulator::add_point(Trapezoid& integral, double t, double y, bool first) {
  if (!first) integral.sum += 0.5 * (t - integral.t) * (y + integral.y);
  integral.t = t;
  integral.y = y;
}

// A barrier kind's summary over the run. A step counts as violated when h < 0 although the
// filter found the QP feasible; as leaving the set when h turned negative right after a sample
// with h >= 0 where the barrier's own condition was met (with several barriers, a step can be
// infeasible for another barrier while this one's condition holds); as unmet when the
// barrier's condition was not met at the applied input.
void MetricsAccumulator::add(const SampleRecord& s) {
  const bool first = count_ == 0;
  est_.add(s.est_err());
  track_.add(s.true_relative.norm());
  range_.add(s.true_range);
  add_point(c_true_, s.t, s.inv_cond_true, first);
  add_point(c_est_, s.t, s.inv_cond_estimate, first);
  add_point(c_full_, s.t, s.inv_cond_full, first);
  add_point(c_gramian_, s.t, s.gramian_inv_cond, first);
  add_point(pos_var_max_, s.t, s.ekf_pos_var_max, first);
  if (s.filter_status == FilterStatus::infeasible) m_.filter_infeasible_steps += 1;
  if (s.filter_status == FilterStatus::active) m_.filter_active_steps += 1;
  if (s.nominal_solve.status == SolverStatus::failed) m_.nominal_solver_failures += 1;
  if (s.filter_solve.status == SolverStatus::failed || s.filter_solve.status == SolverStatus::roundoff)
    m_.filter_solver_errors += 1;
  if (s.nominal_solve.status == SolverStatus::max_evaluations) m_.nominal_solver_capped += 1;
  m_.nominal_evaluations_mean += s.nominal_solve.evaluations;
  if (!std::isnan(safety_distance_) || !std::isnan(safety_max_distance_)) {
    if (s.safety_true < 0.0) safety_true_negative_ += 1;
    if (s.safety_filter < 0.0) safety_filter_negative_ += 1;
    if (s.true_range < safety_distance_) range_below_bound_ += 1;      // false when NaN
    if (s.true_range > safety_max_distance_) range_above_bound_ += 1;  // false when NaN
  }
  if (s.range_fresh) range_updates_ += 1;
  range_pings_ += s.ping_sent ? 1 : 0;
  range_dropped_ += s.ping_lost ? 1 : 0;
  range_outliers_ += s.ping_multipath ? 1 : 0;
  range_rejected_ += s.range_rejected;
  target_messages_ += s.target_messages;
  nis_.add(s.nis, s.nis_dof);
  nees_pos_.add(s.nees_position, 2.0);
  nees_.add(s.nees, static_cast<double>(s.estimate.size()));
  last_target_err_ = s.target_err;
  if (s.t >= settle_time_) {
    settled_target_.add(s.target_err);
    settled_pursuit_.add(s.pursuit_err);
    ++settled_count_;
  }
  for (BarrierState& b : barriers_) {
    if (b.index < 0) continue;
    const BarrierReport& r = s.barriers[static_cast<std::size_t>(b.index)];
    b.min = std::min(b.min, r.value);
    if (r.value < 0.0 && s.filter_status != FilterStatus::infeasible) b.violated += 1;
    if (!r.met) b.unmet += 1;
    if (!first && r.value < 0.0 && b.previous_value >= 0.0 && b.previous_met) b.left_set += 1;
    b.slack_max = std::max(b.slack_max, r.slack);
    b.previous_value = r.value;
    b.previous_met = r.met;
  }
  ++count_;
}

RunMetrics MetricsAccumulator::finish(const LoopTimings& timings, const IntegratorStats& integrator,
                                      const RunHealth& h) const {
  RunMetrics m = m_;
  const double n = static_cast<double>(std::max<std::size_t>(1, count_));
  m.est_err_max_m = est_.max;
  m.est_err_mean_m = est_.sum / n;
  m.est_err_min_m = est_.min;
  m.track_err_max_m = track_.max;
  m.track_err_mean_m = track_.sum / n;
  m.track_err_min_m = track_.min;
  m.range_min_m = range_.min;
  m.obs_score_s = c_true_.sum;
  m.obs_score_est_s = c_est_.sum;
  m.obs_score_full_s = c_full_.sum;
  m.nominal_evaluations_mean /= n;
  m.wall_time_s = timings.total;
  m.controller_time_s = timings.nominal + timings.filter;
  m.controller_time_per_step_us = 1e6 * m.controller_time_s / n;
  m.integrator_steps = static_cast<double>(integrator.steps);
  m.obs_score_gramian_s = c_gramian_.sum;
  m.ekf_pos_var_max_integral_m2s = pos_var_max_.sum;
  // NaN in all of a kind's columns when the run has no such barrier.
  for (std::size_t k = 0; k < kBarrierCount; ++k) {
    const BarrierState& b = barriers_[k];
    BarrierStatistics& out = m.barriers[k];
    if (b.index < 0) {
      out.min = out.violated_steps = out.left_set_steps = out.slack_max = out.unmet_steps =
          std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    out = {b.min, b.violated, b.left_set, b.slack_max, b.unmet};
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool lower = !std::isnan(safety_distance_), upper = !std::isnan(safety_max_distance_);
  m.safety_true_negative_steps = lower || upper ? safety_true_negative_ : nan;
  m.safety_filter_negative_steps = lower || upper ? safety_filter_negative_ : nan;
  m.range_below_bound_steps = lower ? range_below_bound_ : nan;
  m.range_above_bound_steps = upper ? range_above_bound_ : nan;
  m.health_ok = h.ok() ? 1.0 : 0.0;
  m.health_covariance_failures = static_cast<double>(h.covariance_failures);
  m.health_first_covariance_failure_step = static_cast<double>(h.first_covariance_failure_step);
  m.health_barrier_violations = static_cast<double>(h.barrier_violations);
  m.health_barrier_residual_min = h.barrier_residual_min;
  m.health_rotation_drift_max = h.rotation_drift_max;
  m.range_updates = range_updates_;
  m.range_pings = range_pings_;
  m.range_dropped = range_dropped_;
  m.range_outliers = range_outliers_;
  m.range_rejected = range_rejected_;
  m.target_messages = target_messages_;
  nis_.finish(m.nis_mean, m.nis_band_low, m.nis_band_high);
  nees_pos_.finish(m.nees_pos_mean, m.nees_pos_band_low, m.nees_pos_band_high);
  nees_.finish(m.nees_mean, m.nees_band_low, m.nees_band_high);
  // NaN where the run has no such error, or no sample after settle_time.
  const double settled = settled_count_ > 0 ? static_cast<double>(settled_count_) : nan;
  m.target_err_mean_m = settled_target_.sum / settled;
  m.target_err_final_m = last_target_err_;
  m.pursuit_err_mean_m = settled_pursuit_.sum / settled;
  return m;
}

RunMetrics compute_metrics(const RunRecord& record) {
  MetricsAccumulator acc(record.labels.barrier_names, record.labels.safety_distance, record.labels.safety_max_distance,
                         record.labels.settle_time);
  for (const SampleRecord& s : record.samples) acc.add(s);
  return acc.finish(record.timings, record.integrator, record.health);
}

namespace {

// NaN by design where the run has no such quantity: no update (NIS), an estimator that does not
// name its truth (NEES of the state), no target estimate or no tracking reference, no sample
// after settle_time.
bool optional_column(const std::string& name) {
  static const char* const optional[] = {"nis_mean", "nis_band_low", "nis_band_high", "nees_pos_mean",
                                         "nees_pos_band_low", "nees_pos_band_high", "nees_mean", "nees_band_low",
                                         "nees_band_high", "target_err_mean_m", "target_err_final_m",
                                         "pursuit_err_mean_m"};
  for (const char* n : optional)
    if (name == n) return true;
  return false;
}

}  // namespace

bool column_may_be_nan(const MetricColumn& column) {
  return column.barrier >= 0 || optional_column(column.name) || column.name == "safety_true_negative_steps" ||
         column.name == "safety_filter_negative_steps" || column.name == "range_below_bound_steps" ||
         column.name == "range_above_bound_steps";
}

std::optional<std::string> nonfinite_column(const RunMetrics& metrics, const std::vector<std::string>& present) {
  auto present_kind = [&](BarrierKind kind) {
    return std::find(present.begin(), present.end(), to_string(kind)) != present.end();
  };
  // The safety columns are NaN by design when the run has no safety barrier, a barrier's columns
  // when the run does not have it.
  auto absent_barrier_column = [&](const MetricColumn& column) {
    if (column.barrier >= 0) return !present_kind(kBarrierKinds[static_cast<std::size_t>(column.barrier)]);
    // The bounds' columns: NaN when no present barrier keeps that kind of bound.
    auto none_with = [&](auto keeps) {
      for (const BarrierKind kind : kBarrierKinds)
        if (keeps(range_bound_of(kind)) && present_kind(kind)) return false;
      return true;
    };
    if (column.name == "safety_true_negative_steps" || column.name == "safety_filter_negative_steps")
      return none_with([](RangeBound b) { return b != RangeBound::none; });
    if (column.name == "range_below_bound_steps") return none_with([](RangeBound b) { return b == RangeBound::lower; });
    if (column.name == "range_above_bound_steps") return none_with([](RangeBound b) { return b == RangeBound::upper; });
    return optional_column(column.name);
  };
  for (const MetricColumn& c : metric_columns()) {
    const double v = c.of(metrics);
    if (std::isfinite(v) || (std::isnan(v) && absent_barrier_column(c))) continue;
    return c.name + " is " + (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
  }
  return std::nullopt;
}

void check_finite(const RunMetrics& metrics, const std::vector<std::string>& barrier_names) {
  if (const std::optional<std::string> column = nonfinite_column(metrics, barrier_names)) {
    throw NonfiniteResult("non-finite result: " + *column +
                          " (the scenario's values are beyond what the numerics can carry; exit 0 promises finite "
                          "results)");
  }
}

RunMetrics checked_metrics(const RunRecord& record) {
  RunMetrics metrics = compute_metrics(record);
  check_finite(metrics, record.labels.barrier_names);
  return metrics;
}

}  // namespace obs_track
