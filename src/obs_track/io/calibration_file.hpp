#pragma once
// The calibration file's format and its reader, here in io/ with the other files' readers (the
// one place that knows YAML); calibration/ searches what it describes. A calibration file: which table to match, the scenarios that make its columns, the seeds, the
// distance's weights, the parameters with their bounds and the search. Read with the scenario
// files' machinery (io/map_reader.hpp), so an unknown key, a wrong type or a bad bound is one
// located line ("FILE:LINE:COL: parameters[1].max: ...").
//
//   calibration_version: 1
//   name: table1                       # default: the file's stem
//   paper: ../paper/table1/paper.csv   # the published table; paths relative to this file
//   scenarios: [../paper/table1/state_nocbf.yaml, ...]   # each named as a row of the paper CSV
//   seeds: 1-20                        # N or A-B
//   set: {simulation.duration: 50}     # fixed values for every run (optional)
//   distance:
//     floor: 0.001                     # both sides raised to it before the log (table_distance.hpp)
//     weights: {track_err_min_m: 0.5}  # per column; 1 where not given
//     columns: [obs_score_s, ...]      # optional; default: every column the paper gives
//   search:
//     algorithm: sbplx                 # sbplx, bobyqa or neldermead (search.hpp)
//     max_evaluations: 150
//     initial_step: 0.25               # in the unit coordinate of each parameter
//     x_tolerance: 0.0001
//   parameters:                        # none: the table's distance is evaluated once
//     - key: noise.range_std
//       min: 0.05
//       max: 1.0
//       scale: log                     # log or linear (default linear)
//       start: 0.2
//     - key: ekf.process_std
//       name: ekf_q_scale              # the log's column (default: the key)
//       factor_of: [0.003, 0.003, 0.01, 0.005]   # a list key: this list times the value
//       {min: 0.1, max: 10, scale: log, start: 1}
//
// Each bound and start is also loaded into every scenario (with the other parameters at their
// starts and the fixed values set): a value the scenario refuses is reported at the bound.

#include <cstdint>
#include <string>
#include <vector>

#include "obs_track/calibration/distance_params.hpp"
#include "obs_track/calibration/parameter_space.hpp"
#include "obs_track/calibration/search_params.hpp"

namespace obs_track::calibration {

struct CalibrationSpec {
  std::string path;                 // the file as given
  std::string name;                 // default: the file's stem
  std::string paper_path;           // resolved against the file's directory
  std::vector<std::string> scenario_paths;  // resolved
  std::vector<std::string> scenario_names;  // each scenario's name (its row in the paper CSV)
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> settings;  // "KEY=TEXT" for every run, before the parameters'
  DistanceSettings distance;
  std::vector<std::string> columns;   // the distance's columns, in metric_columns() order
  TableValues paper;                  // the paper's values
  ParameterSpace space;
  SearchSettings search;
};

// The most evaluations a file may ask for; each is a table's worth of runs.
inline constexpr int kMaxEvaluations = 100000;

// Reads and checks a calibration file. Throws io::ScenarioError with every problem, one
// located line each.
CalibrationSpec load_calibration_spec(const std::string& path);

// The same for text in memory known as `path` (relative paths resolve against its directory).
CalibrationSpec load_calibration_spec_text(const std::string& text, const std::string& path);

}  // namespace obs_track::calibration
