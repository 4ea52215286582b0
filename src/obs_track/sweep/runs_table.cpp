#include "obs_track/sweep/runs_table.hpp"
#include "obs_track/math/text_excerpt.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/team_writer.hpp"
#include "obs_track/math/finite_number.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/sweep/run_plan.hpp"

namespace obs_track::sweep {
namespace {

// Fields before the varied values.
constexpr std::size_t kLeading = 4;   // run,name,status,error

// The tables' columns for a sweep of one tracker (team_trackers 0) or of teams of up to
// team_trackers trackers: the labels between scenario and seed, and the numbers after it with
// whether each may be empty by design. Made once per size (a result is checked often).
struct Columns {
  std::vector<std::string> labels;
  std::vector<std::string> numbers;
  std::vector<char> may_be_nan;
  std::size_t team_numbers = 0;  // a team's own columns, before tracker 1's
};

const Columns& columns_of(std::size_t team_trackers) {
  static std::mutex mutex;
  static std::map<std::size_t, Columns> made;  // nodes stay put as others are added
  const std::lock_guard<std::mutex> guard(mutex);
  auto [it, added] = made.try_emplace(team_trackers);
  Columns& c = it->second;
  if (!added) return c;
  if (team_trackers == 0) {
    c.labels = {"vehicle", "controller", "filter", "feedback"};
    for (const MetricColumn& m : metric_columns()) {
      c.numbers.emplace_back(m.name);
      c.may_be_nan.push_back(column_may_be_nan(m));
    }
    return c;
  }
  c.labels = {"estimation", "fusion"};
  c.numbers = io::team_result_columns(team_trackers);
  c.team_numbers = io::team_metric_columns().size();
  for (const io::TeamMetricColumn& t : io::team_metric_columns()) c.may_be_nan.push_back(io::team_column_may_be_nan(t.name));
  for (std::size_t i = 0; i < team_trackers; ++i)
    for (const MetricColumn& m : metric_columns()) c.may_be_nan.push_back(column_may_be_nan(m));
  return c;
}

const Columns& columns_of(const SweepPlan& plan) { return columns_of(plan.team_trackers); }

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

// scenario, the labels, seed.
std::size_t metrics_offset(const SweepPlan& plan) {
  return kLeading + plan.keys.size() + (plan.has_replicates ? 1 : 0) + columns_of(plan).labels.size() + 2;
}

}  // namespace

const std::vector<std::string>& result_column_names(const SweepPlan& plan) { return columns_of(plan).numbers; }

std::string runs_csv_header(const SweepPlan& plan) {
  std::string out = "run,name,status,error";
  for (const std::string& k : plan.keys) {
    out += ',';
    out += io::csv_field(k);
  }
  if (plan.has_replicates) out += ",replicate";
  out += ",scenario";
  for (const std::string& l : columns_of(plan).labels) {
    out += ',';
    out += l;
  }
  out += ",seed";
  for (const std::string& n : columns_of(plan).numbers) {
    out += ',';
    out += n;
  }
  return out + "\n";
}

namespace {

// A row's end: its resolved scenario (relative to the output directory: the same wherever the
// sweep or its shards were started from), its labels, its seed and its numbers (none: empty).
std::string finish_row(std::string out, const SweepPlan& plan, const PlannedRun& run,
                       const std::vector<std::string>& labels, const std::vector<double>* numbers) {
  out += ',';
  out += io::csv_field(run.name + "/scenario.yaml");
  for (const std::string& l : labels) {
    out += ',';
    out += l;
  }
  out += ',';
  out += std::to_string(run.seed);
  const std::size_t count = columns_of(plan).numbers.size();
  for (std::size_t c = 0; c < count; ++c) {
    out += ',';
    if (numbers) io::append_number(out, (*numbers)[c]);
  }
  out += '\n';
  return out;
}

}  // namespace

std::string runs_csv_row(const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                         const BatchOutcome& outcome) {
  std::vector<double> numbers;
  if (outcome.metrics)
    for (const MetricColumn& c : metric_columns()) numbers.push_back(c.of(*outcome.metrics));
  return finish_row(leading(plan, run, outcome.metrics ? "ok" : "failed", outcome.error), plan, run,
                    {to_string(scenario.vehicle), to_string(scenario.nominal), to_string(scenario.filter),
                     to_string(scenario.feedback)},
                    outcome.metrics ? &numbers : nullptr);
}

std::string runs_csv_row(const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                         const TeamOutcome& outcome) {
  std::vector<double> numbers;
  if (outcome.result) numbers = io::team_result_values(*outcome.result, plan.team_trackers);
  return finish_row(leading(plan, run, outcome.result ? "ok" : "failed", outcome.error), plan, run,
                    {to_string(scenario.team.estimation), to_string(scenario.team.fusion)},
                    outcome.result ? &numbers : nullptr);
}

std::string missing_row(const SweepPlan& plan, const PlannedRun& run) {
  const std::vector<std::string> no_labels(columns_of(plan).labels.size());
  return finish_row(leading(plan, run, "missing", "no result (not run, or interrupted)"), plan, run, no_labels, nullptr);
}

RunRow parse_runs_row(const SweepPlan& plan, std::string_view line) {
  const std::vector<std::string> f = split_csv_line(line);
  const std::size_t offset = metrics_offset(plan);
  const Columns& columns = columns_of(plan);
  if (f.size() != offset + columns.numbers.size())
    throw std::runtime_error("expected " + std::to_string(offset + columns.numbers.size()) + " fields, got " +
                             std::to_string(f.size()));
  RunRow row{f[2], {}};
  if (row.status != "ok" && row.status != "failed")
    throw std::runtime_error("status: expected ok or failed, got " + quoted_excerpt(f[2]));
  if (row.status != "ok") return row;
  // A result file is read back as any input is: each metric a finite number (a run that gave a
  // non-finite one failed, exit 3, and wrote no 'ok' row), named by its column when it is not.
  const std::size_t per_tracker = metric_columns().size();
  for (std::size_t i = offset; i < f.size(); ++i) {
    const std::string& text = f[i];
    const std::size_t c = i - offset;
    const std::string& name = columns.numbers[c];
    // A barrier the run does not have leaves its columns empty or NaN (sim/metrics.hpp); so do
    // the columns of trackers past a smaller team's last (its first column, trackers, says where).
    const bool past_team = plan.team() && c >= columns.team_numbers &&
                           static_cast<double>((c - columns.team_numbers) / per_tracker + 1) > row.metrics.front();
    const bool absent = text.empty() || text == "nan" || text == "-nan";
    if (absent) {
      if (!columns.may_be_nan[c] && !past_team)
        throw std::runtime_error(name + ": expected a finite number, got " + quoted_excerpt(text));
      row.metrics.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const std::optional<double> value = parse_finite(text);
    if (!value)
      throw std::runtime_error(name + ": expected a finite number, got " + quoted_excerpt(text));
    if (past_team)
      throw std::runtime_error(name + ": expected nan (the team has " + f[offset] + " trackers), got " + quoted_excerpt(text));
    // A team's first number, its size, says where its trackers' columns end: checked before any is read.
    if (plan.team() && c == 0 &&
        (*value < 1 || *value > static_cast<double>(plan.team_trackers) || *value != std::floor(*value)))
      throw std::runtime_error("trackers: expected a team's size from 1 to " + std::to_string(plan.team_trackers) +
                               ", got " + quoted_excerpt(text));
    row.metrics.push_back(*value);
  }
  return row;
}

}  // namespace obs_track::sweep
