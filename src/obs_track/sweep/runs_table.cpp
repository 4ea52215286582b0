#include "obs_track/sweep/runs_table.hpp"
#include "obs_track/math/text_excerpt.hpp"

#include <limits>
#include <stdexcept>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/math/finite_number.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/sweep/run_plan.hpp"

namespace obs_track::sweep {
namespace {

// Fields before the varied values, and between them and the metrics.
constexpr std::size_t kLeading = 4;   // run,name,status,error
constexpr std::size_t kLabels = 6;    // scenario,vehicle,controller,filter,feedback,seed

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

std::string leading(const SweepPlan& plan, const PlannedRun& run, const char* status, const std::string& error) {
  std::string out = std::to_string(run.index);
  for (const std::string& field : {io::csv_field(run.name), std::string(status), io::csv_field(one_line(error))}) {
    out += ',';
    out += field;
  }
  for (const std::string& v : plan.group_values[run.group]) {
    out += ',';
    out += io::csv_field(v);
  }
  if (run.replicate) {
    out += ',';
    out += std::to_string(*run.replicate);
  }
  return out;
}

std::size_t metrics_offset(const SweepPlan& plan) {
  return kLeading + plan.keys.size() + (plan.has_replicates ? 1 : 0) + kLabels;
}

}  // namespace

std::string runs_csv_header(const SweepPlan& plan) {
  std::string out = "run,name,status,error";
  for (const std::string& k : plan.keys) {
    out += ',';
    out += io::csv_field(k);
  }
  if (plan.has_replicates) out += ",replicate";
  out += ",scenario,vehicle,controller,filter,feedback,seed";
  for (const MetricColumn& c : metric_columns()) out += std::string(",") + c.name;
  return out + "\n";
}

std::string runs_csv_row(const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                         const BatchOutcome& outcome) {
  std::string out = leading(plan, run, outcome.metrics ? "ok" : "failed", outcome.error);
  // The run's own resolved scenario, relative to the output directory: the same wherever the
  // sweep or its shards were started from.
  out += ',';
  out += io::csv_field(run.name + "/scenario.yaml") + "," + to_string(scenario.vehicle) + "," +
         to_string(scenario.nominal) + "," + to_string(scenario.filter) + "," + to_string(scenario.feedback) + "," +
         std::to_string(run.seed);
  for (const MetricColumn& c : metric_columns()) {
    out += ',';
    if (outcome.metrics) io::append_number(out, c.of(*outcome.metrics));
  }
  return out + "\n";
}

std::string missing_row(const SweepPlan& plan, const PlannedRun& run) {
  std::string out = leading(plan, run, "missing", "no result (not run, or interrupted)");
  out += ',';
  out += io::csv_field(run.name + "/scenario.yaml") + ",,,,," + std::to_string(run.seed);
  out += std::string(metric_columns().size(), ',');
  return out + "\n";
}

RunRow parse_runs_row(const SweepPlan& plan, std::string_view line) {
  const std::vector<std::string> f = split_csv_line(line);
  const std::size_t offset = metrics_offset(plan);
  if (f.size() != offset + metric_columns().size())
    throw std::runtime_error("expected " + std::to_string(offset + metric_columns().size()) + " fields, got " +
                             std::to_string(f.size()));
  RunRow row{f[2], {}};
  if (row.status != "ok" && row.status != "failed")
    throw std::runtime_error("status: expected ok or failed, got " + quoted_excerpt(f[2]));
  if (row.status != "ok") return row;
  // A result file is read back as any input is: each metric a finite number (a run that gave a
  // non-finite one failed, exit 3, and wrote no 'ok' row), named by its column when it is not.
  for (std::size_t i = offset; i < f.size(); ++i) {
    const std::string& text = f[i];
    const MetricColumn& column = metric_columns()[i - offset];
    const std::string& name = column.name;
    // A barrier the run does not have leaves its columns empty or NaN (sim/metrics.hpp).
    const bool absent = text.empty() || text == "nan" || text == "-nan";
    if (absent) {
      if (!column_may_be_nan(column)) throw std::runtime_error(name + ": expected a finite number, got " + quoted_excerpt(text));
      row.metrics.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const std::optional<double> value = parse_finite(text);
    if (!value)
      throw std::runtime_error(name + ": expected a finite number, got " + quoted_excerpt(text));
    row.metrics.push_back(*value);
  }
  return row;
}

}  // namespace obs_track::sweep
