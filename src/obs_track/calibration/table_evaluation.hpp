#pragma once
// One point of a calibration: every scenario of the table over every seed, with the same
// --set values, on the batch runner's threads; the cells are the means over the seeds of the
// runs that finished.

#include <cstdint>
#include <string>
#include <vector>

#include "obs_track/calibration/table_distance.hpp"

namespace obs_track::calibration {

struct TableEvaluation {
  TableValues means;    // scenario name -> column -> mean over the seeds that ran
  int runs_failed = 0;
  std::string first_error;  // "SCENARIO seed N: why", for the first failed run
};

// Throws io::ScenarioError when a scenario refuses the overrides. jobs <= 0: every core.
TableEvaluation evaluate_table(const std::vector<std::string>& scenario_paths, const std::vector<std::string>& overrides,
                               const std::vector<std::uint64_t>& seeds, const std::vector<std::string>& columns, int jobs);

}  // namespace obs_track::calibration
