#include "obs_track/sweep/run_store.hpp"

#include <fstream>
#include <optional>
#include <sstream>

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sweep/aggregate.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/sweep/runs_table.hpp"

namespace obs_track::sweep {
namespace {

namespace fs = std::filesystem;

constexpr const char* kResult = "result.csv";

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read '" + path.string() + "'");
  return text.str();
}

// A temporary of io::write_file_atomic: ".NAME.<16 hex>.tmp".
bool is_temporary(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 5 && name.front() == '.' && name.ends_with(".tmp");
}

}  // namespace

fs::path run_directory(const fs::path& dir, const PlannedRun& run) { return dir / run.name; }

void prepare_plan(const fs::path& dir, const std::string& plan_text) {
  const fs::path path = dir / "plan.csv";
  if (const std::optional<std::string> existing = read_file(path)) {
    if (*existing == plan_text) return;
    throw PlanMismatch(dir.string() + ": holds the runs of a different sweep (its plan.csv differs: other axes, "
                                      "values, seeds or scenario settings); use another output directory");
  }
  io::write_file_atomic(path, plan_text);
}

bool run_finished(const fs::path& dir, const PlannedRun& run) {
  return fs::exists(run_directory(dir, run) / kResult);
}

void clear_unfinished(const fs::path& dir, const PlannedRun& run) {
  std::error_code ignored;
  fs::remove_all(run_directory(dir, run), ignored);
}

void remove_temporaries(const fs::path& dir) {
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error))
    if (e.is_regular_file() && is_temporary(e.path())) fs::remove(e.path(), error);
}

void store_run(const fs::path& dir, const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
               io::TimeseriesWriter* timeseries, const BatchOutcome& outcome) {
  const fs::path out = run_directory(dir, run);
  fs::create_directories(out);
  io::write_file_atomic(out / "scenario.yaml", io::scenario_to_yaml(scenario));
  if (outcome.metrics) {
    if (timeseries) timeseries->commit();
    const io::SummaryRow row{run.name + "/scenario.yaml", outcome.labels, scenario.noise.seed, *outcome.metrics};
    io::write_file_atomic(out / "summary.csv", io::summary_csv_header() + io::summary_csv_line(row));
  }
  // Last: from here on the run counts as finished.
  io::write_file_atomic(out / kResult, runs_csv_header(plan) + runs_csv_row(plan, run, scenario, outcome));
}

CollectCounts collect_tables(const fs::path& dir) {
  const std::optional<std::string> plan_text = read_file(dir / "plan.csv");
  if (!plan_text) throw std::runtime_error(dir.string() + ": no plan.csv (not a sweep output directory)");
  const SweepPlan plan = parse_plan_csv(*plan_text);
  const std::string header = runs_csv_header(plan);
  std::string runs = header;
  std::vector<RunRow> rows;
  CollectCounts counts;
  for (const PlannedRun& run : plan.runs) {
    const fs::path path = run_directory(dir, run) / kResult;
    const std::optional<std::string> text = read_file(path);
    if (!text) {
      runs += missing_row(plan, run);
      rows.push_back({"missing", {}});
      ++counts.missing;
      continue;
    }
    if (!text->starts_with(header) || text->size() == header.size() || text->back() != '\n')
      throw std::runtime_error(path.string() + ": not a result of this sweep (its header differs)");
    const std::string_view line = std::string_view(*text).substr(header.size());
    try {
      rows.push_back(parse_runs_row(plan, line.substr(0, line.size() - 1)));
    } catch (const std::exception& e) {
      throw std::runtime_error(path.string() + ": " + e.what());
    }
    (rows.back().status == "ok" ? counts.ok : counts.failed) += 1;
    runs += line;
  }
  io::write_file_atomic(dir / "runs.csv", runs);
  io::write_file_atomic(dir / "aggregate.csv", aggregate_csv(plan, rows));
  return counts;
}

}  // namespace obs_track::sweep
