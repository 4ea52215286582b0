#pragma once
// A sweep's output directory, and what makes it safe to kill and resume:
//   DIR/plan.csv          the runs (run_plan.hpp); a rerun must find the same plan
//   DIR/<run>/            scenario.yaml, summary.csv, timeseries.csv (unless turned off; a team's
//                         trackers.csv beside it), and
//   DIR/<run>/result.csv  written last: the run's runs.csv row and its scenario hash, its
//                         "finished" marker (check_result)
//   DIR/runs.csv, DIR/aggregate.csv   made from the result files (collect_tables)
// Every file is written to a temporary name and renamed (io::write_file_atomic), so a file
// with its final name is complete; a run without result.csv is unfinished whatever else its
// directory holds, and is cleared and redone. Rename needs no fsync to survive a killed
// process; surviving a power loss would (not done, for speed).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "obs_track/io/team_writer.hpp"
#include "obs_track/io/timeseries_writer.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/run_record.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/sweep/team_outcome.hpp"

namespace obs_track::sweep {

// The directory holds another sweep's runs (its plan.csv differs).
class PlanMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::filesystem::path run_directory(const std::filesystem::path& dir, const PlannedRun& run);

// Writes DIR/plan.csv (plan_csv's text, streamed), or checks that the one there is it. Throws
// PlanMismatch.
void prepare_plan(const std::filesystem::path& dir, const SweepPlan& plan);

// prepare_plan's check alone (for --dry-run): true when DIR/plan.csv is the plan's text, false
// when there is none; throws PlanMismatch when it differs. Neither is held whole.
bool check_plan(const std::filesystem::path& dir, const SweepPlan& plan);

// Whether a result.csv's text is `run`'s: the plan's header, one row, and the run's scenario
// hash as the last line. `row` is the row (with its newline) when it is; else `problem` says why.
struct ResultCheck {
  std::optional<std::string> row;
  std::string problem;
};
ResultCheck check_result(const std::string& text, const SweepPlan& plan, const PlannedRun& run);

// A sharded sweep's directory records its number of shards (DIR/sharding.txt, written by the first
// shard): a shard of another number would split the runs another way (some done twice, or by two
// processes at once), so it is refused (PlanMismatch). `record` false: check only (--dry-run).
void check_sharding(const std::filesystem::path& dir, const Shard& shard, bool record);

// Why the result.csv `run` has in DIR does not count ("FILE: PROBLEM"), or nullopt when it has
// none or it counts.
std::optional<std::string> result_problem(const std::filesystem::path& dir, const SweepPlan& plan, const PlannedRun& run);

// Whether `run` has a result in DIR that check_result accepts (a stale one does not count).
bool run_finished(const std::filesystem::path& dir, const SweepPlan& plan, const PlannedRun& run);

// Removes what an interrupted attempt at `run` left (partial outputs, temporaries); false, removing
// nothing, when its place holds something that is not a directory (a link, a file).
[[nodiscard]] bool clear_unfinished(const std::filesystem::path& dir, const PlannedRun& run);

// Removes temporaries of interrupted writes in DIR itself (runs.csv, aggregate.csv).
void remove_temporaries(const std::filesystem::path& dir);

// Writes a run's outputs and then its result.csv: for a finished run (outcome.metrics set) its
// streamed timeseries is committed (when the plan keeps one: `timeseries` not null) and its
// summary written. Throws std::runtime_error when a file cannot be written.
void store_run(const std::filesystem::path& dir, const SweepPlan& plan, const PlannedRun& run,
               const Scenario& scenario, io::TimeseriesWriter* timeseries, const BatchOutcome& outcome);

// The same for a team's run (team_outcome.hpp): `files` (not null when the plan keeps timeseries)
// is committed, timeseries.csv and trackers.csv, and summary.csv is the team's (io/team_writer.hpp).
void store_team_run(const std::filesystem::path& dir, const SweepPlan& plan, const PlannedRun& run,
                    const Scenario& scenario, io::TeamFilesWriter* files, const TeamOutcome& outcome);

struct CollectCounts {
  std::size_t ok = 0, failed = 0, missing = 0;
  std::size_t stale = 0;  // of the missing: a result.csv is there but of another plan, or unreadable
  std::vector<std::string> refused;  // each such file with its problem ("FILE: line 2: COLUMN: ...")
};

// Reads DIR/plan.csv and every run's result.csv, writes DIR/runs.csv and DIR/aggregate.csv.
// Runs without a result get status missing. Throws std::runtime_error on unreadable or
// inconsistent files.
CollectCounts collect_tables(const std::filesystem::path& dir);

}  // namespace obs_track::sweep
