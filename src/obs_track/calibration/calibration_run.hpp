#pragma once
// A calibration from its file to its evaluations: the search (search.hpp) proposes points in
// the unit box, each is mapped to its settings (parameter_space.hpp), the table is run there
// (table_evaluation.hpp) and compared with the paper's (table_distance.hpp). Every evaluation
// is kept, in order. Everything but the wall times is a function of the file: the runs are
// seeded, the batch returns them in input order and the search draws no random numbers.

#include <functional>
#include <string>
#include <vector>

#include "obs_track/calibration/search.hpp"
#include "obs_track/calibration/table_distance.hpp"
#include "obs_track/io/calibration_file.hpp"

namespace obs_track::calibration {

struct EvaluationRecord {
  int index = 0;                // 1, 2, ...
  std::vector<double> values;   // each parameter's value
  TableDistance distance;       // the cells and D
  int runs_failed = 0;
  std::string first_error;
  double wall_time_s = 0;       // the evaluation's runs, on the clock
};

struct CalibrationResult {
  std::vector<EvaluationRecord> evaluations;
  std::size_t best = 0;         // index into evaluations of the least distance (the first on ties)
  std::string stop_reason;
  double wall_time_s = 0;
};

// An evaluation read back from an earlier log of the same file (calibration_log.hpp): the
// search's points are a function of the file, so a log's rows are the first points again.
struct LoggedEvaluation {
  std::vector<std::string> values;  // each parameter's value as the log wrote it
  TableValues means;                // ours, per cell, as logged
  int runs_failed = 0;
  double distance = 0;              // as logged (exact)
  double wall_time_s = 0;
};

// Runs the calibration on `jobs` threads (<= 0: every core). after_each is called after every
// evaluation with the result so far (to write the log as it grows, to print progress). With
// `replay`, the search's first points take their results from it instead of running, as long
// as each point's values are the logged ones to the last digit (a resumed calibration); from
// the first that differs on, and beyond its end, the points are run.
CalibrationResult run_calibration(const CalibrationSpec& spec, int jobs,
                                  const std::function<void(const CalibrationResult&)>& after_each = {},
                                  const std::vector<LoggedEvaluation>& replay = {});

}  // namespace obs_track::calibration
