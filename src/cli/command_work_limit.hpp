#pragma once
// The limit on one command's total work (limits::kMaxSamplesPerCommand): table and bench add up
// their runs' samples before starting any of them.

#include <cstddef>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"

namespace obs_track::cli {

// Samples one run of `scenario` takes (t = 0, dt, ..., duration).
double samples_per_run(const Scenario& scenario);

// Unless `force`, prints "obs_track COMMAND: ... above the limit ..." and returns false when
// `runs_each` runs of every scenario exceed the limit.
bool within_work_limit(const char* command, const std::vector<Scenario>& scenarios, double runs_each, bool force);

}  // namespace obs_track::cli
