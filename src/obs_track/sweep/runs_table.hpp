#pragma once
// runs.csv: one row per run, in run-index order, whatever the number of threads or shards:
//   run,name,status,error,<varied keys>[,replicate],scenario,vehicle,controller,filter,feedback,
//   seed,<every summary metric column>
// status is ok, failed (error says why; the metrics are empty) or missing (collect found no
// result: not run yet, or interrupted). The clock-dependent columns (metrics.hpp: wall_time_s,
// controller_time_s, controller_time_per_step_us) are the only ones that vary between runs.

#include <optional>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sweep/run_plan.hpp"

namespace obs_track::sweep {

std::string runs_csv_header(const SweepPlan& plan);
// The row of a finished run (outcome.metrics empty: failed with outcome.error).
std::string runs_csv_row(const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                         const BatchOutcome& outcome);
std::string missing_row(const SweepPlan& plan, const PlannedRun& run);

// A row read back: its status and, for an ok run, every metric in metric_columns() order.
struct RunRow {
  std::string status;
  std::vector<double> metrics;
};
// Throws std::runtime_error when the line does not have the header's shape.
RunRow parse_runs_row(const SweepPlan& plan, std::string_view line);

}  // namespace obs_track::sweep
