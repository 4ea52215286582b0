#include "obs_track/io/team_writer.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "obs_track/io/results_csv.hpp"

namespace obs_track::io {

namespace {

constexpr std::size_t kBlock = 1 << 16;

constexpr TeamMetricColumn kTeamColumns[] = {
    {"trackers", &TeamMetrics::trackers},
    {"target_err_mean_m", &TeamMetrics::target_err_mean_m},
    {"target_err_final_m", &TeamMetrics::target_err_final_m},
    {"target_err_worst_m", &TeamMetrics::target_err_worst_m},
    {"pursuit_err_mean_m", &TeamMetrics::pursuit_err_mean_m},
    {"nees_mean", &TeamMetrics::nees_mean},
    {"messages_sent", &TeamMetrics::messages_sent},
    {"messages_delivered", &TeamMetrics::messages_delivered},
    {"messages_lost", &TeamMetrics::messages_lost},
    {"bytes_sent", &TeamMetrics::bytes_sent},
    {"separation_min_m", &TeamMetrics::separation_min_m},
    {"est_err_mean_m", &TeamMetrics::est_err_mean_m},
    {"est_err_worst_m", &TeamMetrics::est_err_worst_m},
    {"nees_pos_mean", &TeamMetrics::nees_pos_mean},
    {"inter_tracker_ranges", &TeamMetrics::inter_tracker_ranges},
    {"wall_time_s", &TeamMetrics::wall_time_s},
    {"joint_relaxed_samples", &TeamMetrics::joint_relaxed_samples},
    {"joint_solver_errors", &TeamMetrics::joint_solver_errors},
};

}  // namespace

std::span<const TeamMetricColumn> team_metric_columns() { return kTeamColumns; }

bool team_column_may_be_nan(const std::string& name) {
  static const char* const optional[] = {"target_err_mean_m", "target_err_final_m", "target_err_worst_m",
                                         "pursuit_err_mean_m", "nees_mean", "nees_pos_mean", "separation_min_m"};
  for (const char* n : optional)
    if (name == n) return true;
  return false;
}

std::vector<std::string> team_result_columns(std::size_t trackers) {
  std::vector<std::string> names;
  for (const TeamMetricColumn& c : kTeamColumns) names.emplace_back(c.name);
  for (std::size_t i = 0; i < trackers; ++i)
    for (const MetricColumn& c : metric_columns()) names.push_back("tracker" + std::to_string(i + 1) + "_" + c.name);
  return names;
}

std::vector<double> team_result_values(const TeamResult& result, std::size_t trackers) {
  std::vector<double> row(std::size(kTeamColumns) + trackers * metric_columns().size(), std::nan(""));
  std::size_t c = 0;
  for (const TeamMetricColumn& t : kTeamColumns) row[c++] = result.metrics.*t.member;
  for (std::size_t i = 0; i < std::min(trackers, result.trackers.size()); ++i)
    for (const MetricColumn& m : metric_columns()) row[c++] = m.of(result.trackers[i].metrics);
  return row;
}

TeamRowValues team_row_values(const TeamSample& ts) {
  return {ts.target_position.x(), ts.target_position.y(), ts.separation_min, double(ts.messages_sent),
          double(ts.messages_delivered), double(ts.messages_lost), double(ts.bytes_sent), ts.target_err_mean,
          ts.pursuit_err_mean, ts.est_err_mean, double(ts.inter_tracker_ranges)};
}

long heading_index(const RunLabels& labels) {
  for (std::size_t j = 0; j < labels.state_names.size(); ++j)
    if (labels.state_names[j] == "psi") return static_cast<long>(j);
  return -1;
}

TrackerRowValues tracker_row_values(const SampleRecord& s, long heading) {
  // The absolute position: the target's plus the true relative position.
  const Eigen::Vector2d p = s.target_position + s.true_relative;
  const Eigen::Vector2d q_hat = p - s.estimated_relative;
  const double psi = heading >= 0 ? s.true_state[heading] : std::nan("");
  const double u0 = s.u.size() > 0 ? s.u[0] : std::nan(""), u1 = s.u.size() > 1 ? s.u[1] : std::nan("");
  const double range = s.measurement.size() > 0 ? s.measurement[0] : std::nan("");
  return {p.x(), p.y(), psi, u0, u1, range, s.true_range, s.range_fresh ? 1.0 : 0.0, q_hat.x(),
          q_hat.y(), s.target_err, s.pursuit_err, s.nis, s.nees, s.ekf_pos_var_max, s.est_err()};
}

const std::vector<std::string>& team_row_columns() {
  static const std::vector<std::string> columns{"t",          "target_x",      "target_y",       "separation_min",
                                                "messages_sent", "messages_delivered", "messages_lost", "bytes_sent",
                                                "target_err_mean", "pursuit_err_mean", "est_err_mean", "inter_tracker_ranges"};
  return columns;
}

// The target as each tracker believes it is its own position minus its estimated relative
// position: one column pair for every estimator (of the target, or of the tracker).
const std::vector<std::string>& tracker_row_columns() {
  static const std::vector<std::string> columns{
      "t",        "tracker",       "x",           "y",           "heading",   "u_0",         "u_1",
      "range",    "range_true",    "range_fresh", "target_est_x", "target_est_y", "target_err", "pursuit_err",
      "nis",      "nees",          "pos_var_max", "est_err",      "filter_status"};
  return columns;
}

TeamFilesWriter::TeamFilesWriter(const std::filesystem::path& directory)
    : team_file_(directory / "timeseries.csv"), trackers_file_(directory / "trackers.csv") {}

void TeamFilesWriter::begin(const TeamLabels& labels) {
  // Each vehicle's heading, where its state names one (psi).
  heading_index_.clear();
  for (const RunLabels& l : labels.trackers) heading_index_.push_back(heading_index(l));
  auto header = [](const std::vector<std::string>& columns) {
    std::string h;
    for (const std::string& c : columns) h += (h.empty() ? "" : ",") + c;
    return h + '\n';
  };
  team_block_ = header(team_row_columns());
  trackers_block_ = header(tracker_row_columns());
}

void TeamFilesWriter::add(const TeamSample& ts, const std::vector<const SampleRecord*>& trackers) {
  std::string& o = team_block_;
  append_number(o, ts.t);
  for (double v : team_row_values(ts)) {
    o += ',';
    append_number(o, v);
  }
  o += '\n';
  for (std::size_t i = 0; i < trackers.size(); ++i) {
    const SampleRecord& s = *trackers[i];
    std::string& r = trackers_block_;
    append_number(r, s.t);
    r += ',' + std::to_string(i + 1);
    for (double v : tracker_row_values(s, i < heading_index_.size() ? heading_index_[i] : -1)) {
      r += ',';
      append_number(r, v);
    }
    r += ',';
    r += to_string(s.filter_status);
    r += '\n';
  }
  if (team_block_.size() > kBlock || trackers_block_.size() > kBlock) flush();
}

void TeamFilesWriter::flush() {
  team_file_.write(team_block_);
  trackers_file_.write(trackers_block_);
  team_block_.clear();
  trackers_block_.clear();
}

void TeamFilesWriter::finish() {
  flush();
  team_file_.finish();
  trackers_file_.finish();
}

void TeamFilesWriter::commit() {
  trackers_file_.commit();
  team_file_.commit();
}

std::string team_summary_header(const TeamResult& result) {
  std::string out = "scenario,seed,estimation,fusion";
  for (const TeamMetricColumn& c : kTeamColumns) out += std::string(",") + c.name;
  for (std::size_t i = 0; i < result.trackers.size(); ++i) {
    const std::string prefix = ",tracker" + std::to_string(i + 1) + "_";
    out += prefix + "vehicle" + prefix + "controller" + prefix + "filter" + prefix + "feedback";
    for (const MetricColumn& c : metric_columns()) out += prefix + c.name;
  }
  return out + '\n';
}

std::string team_summary_line(const std::string& scenario, std::uint64_t seed, const TeamResult& result) {
  std::string out = csv_field(scenario) + ',' + std::to_string(seed) + ',' + result.labels.estimation + ',' +
                    result.labels.fusion;
  for (const TeamMetricColumn& c : kTeamColumns) {
    out += ',';
    append_number(out, result.metrics.*c.member);
  }
  for (const RunResult& r : result.trackers) {
    out += ',' + r.labels.vehicle + ',' + r.labels.controller + ',' + r.labels.filter + ',' + r.labels.feedback;
    for (const MetricColumn& c : metric_columns()) {
      out += ',';
      append_number(out, c.of(r.metrics));
    }
  }
  return out + '\n';
}

}  // namespace obs_track::io
