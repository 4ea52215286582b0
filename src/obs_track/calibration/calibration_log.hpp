#pragma once
// The files a calibration writes (obs_track calibrate SPEC -o DIR):
//
//   evaluations.csv  one row per evaluation: evaluation, each parameter's value, each cell
//                    ("SCENARIO:COLUMN", the mean over the seeds), runs_failed, distance,
//                    wall_time_s. Every column but the last is a function of the file alone
//                    (bit-identical from run to run); wall_time_s is the clock's.
//   cells.csv        one row per cell: scenario, column, the paper's value, its weight, and at
//                    the start (evaluation 1) and at the best evaluation ours and ln(ours/paper).
//   best.csv         one row per parameter: name, key, scale, min, max, start, best (the
//                    value) and set (the key's YAML text at the best, as --set takes it).
//   summary.csv      one row: name, algorithm, evaluations, best_evaluation, distance_start,
//                    distance_best, stop_reason, seeds, runs, wall_time_s. Written last: it
//                    marks a complete set (io::write_files_atomic).

#include <string>

#include "obs_track/calibration/calibration_run.hpp"

namespace obs_track::calibration {

std::string evaluations_csv(const CalibrationSpec& spec, const CalibrationResult& result);
std::string cells_csv(const CalibrationSpec& spec, const CalibrationResult& result);
std::string best_csv(const CalibrationSpec& spec, const CalibrationResult& result);
std::string summary_csv(const CalibrationSpec& spec, const CalibrationResult& result);

// The rows of an evaluations.csv that `spec` wrote, to resume from (calibration_run.hpp). Throws
// std::runtime_error when its header is not the one `spec` writes (another file's log) or a row
// is malformed; a last line cut short by a kill is left out.
std::vector<LoggedEvaluation> read_evaluations_csv(const CalibrationSpec& spec, const std::string& text);

}  // namespace obs_track::calibration
