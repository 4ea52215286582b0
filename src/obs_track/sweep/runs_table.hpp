#pragma once
// runs.csv: one row per run, in run-index order, whatever the number of threads or shards:
//   run,name,status,error,<varied keys>[,replicate],scenario,vehicle,controller,filter,feedback,
//   seed,<every summary metric column>
// and for a sweep of teams (scenarios with trackers:)
//   run,name,status,error,<varied keys>[,replicate],scenario,estimation,fusion,seed,
//   <the team's columns>,<tracker<i>_ every metric, for trackers 1 to the sweep's largest team>
// (io/team_writer.hpp: team_result_columns; nan past a smaller team's last tracker).
// status is ok, failed (error says why; the metrics are empty) or missing (collect found no
// result: not run yet, or interrupted). The clock-dependent columns (metrics.hpp: wall_time_s,
// controller_time_s, controller_time_per_step_us) are the only ones that vary between runs.

#include <optional>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/sweep/team_outcome.hpp"

namespace obs_track::sweep {

std::string runs_csv_header(const SweepPlan& plan);
// The row of a finished run (outcome.metrics empty: failed with outcome.error).
std::string runs_csv_row(const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                         const BatchOutcome& outcome);
std::string runs_csv_row(const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                         const TeamOutcome& outcome);
std::string missing_row(const SweepPlan& plan, const PlannedRun& run);

// The numbers of a row, in order: metric_columns()'s names, or a team sweep's.
const std::vector<std::string>& result_column_names(const SweepPlan& plan);

// A row read back: its status and, for an ok run, every number in result_column_names() order.
struct RunRow {
  std::string status;
  std::vector<double> metrics;
};
// Throws std::runtime_error when the line does not have the header's shape.
RunRow parse_runs_row(const SweepPlan& plan, std::string_view line);

}  // namespace obs_track::sweep
