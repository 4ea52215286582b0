#include "obs_track/calibration/calibration_run.hpp"

#include <chrono>

#include "obs_track/calibration/table_evaluation.hpp"

namespace obs_track::calibration {

CalibrationResult run_calibration(const CalibrationSpec& spec, int jobs,
                                  const std::function<void(const CalibrationResult&)>& after_each,
                                  const std::vector<LoggedEvaluation>& replay) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  CalibrationResult result;
  bool replaying = !replay.empty();
  auto objective = [&](const std::vector<double>& unit) {
    const auto t0 = Clock::now();
    EvaluationRecord record;
    record.index = static_cast<int>(result.evaluations.size()) + 1;
    for (std::size_t i = 0; i < unit.size(); ++i) record.values.push_back(spec.space.from_unit(i, unit[i]));
    const std::size_t k = result.evaluations.size();
    if (replaying && k < replay.size()) {
      std::vector<std::string> texts;
      for (double v : record.values) texts.push_back(exact_number(v));
      replaying = texts == replay[k].values;
    }
    if (replaying && k < replay.size()) {
      // The logged cells (as printed) give the cells' table; the logged distance, exact, is the
      // search's value, so that it takes the same path as the run that wrote the log.
      const LoggedEvaluation& logged = replay[k];
      record.distance = table_distance(logged.means, spec.paper, spec.scenario_names, spec.columns, spec.distance);
      record.distance.distance = logged.distance;
      record.runs_failed = logged.runs_failed;
      record.wall_time_s = logged.wall_time_s;
    } else {
      std::vector<std::string> overrides = spec.settings;
      for (const std::string& o : spec.space.overrides(record.values)) overrides.push_back(o);
      const TableEvaluation table = evaluate_table(spec.scenario_paths, overrides, spec.seeds, spec.columns, jobs);
      record.distance = table_distance(table.means, spec.paper, spec.scenario_names, spec.columns, spec.distance);
      record.runs_failed = table.runs_failed;
      record.first_error = table.first_error;
      record.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    const double d = record.distance.distance;
    if (result.evaluations.empty() || d < result.evaluations[result.best].distance.distance)
      result.best = result.evaluations.size();
    result.evaluations.push_back(std::move(record));
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
    if (after_each) after_each(result);
    return d;
  };
  const SearchOutcome outcome = minimise(spec.space.unit_start(), spec.search, objective);
  result.stop_reason = outcome.stop_reason;
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace obs_track::calibration
