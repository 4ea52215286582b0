#pragma once
// The limit on one command's total work (limits::kMaxSamplesPerCommand, in plain samples of
// scenario/run_work.hpp): run, table, bench and sweep add up their runs' work before starting any.

#include <cstddef>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"

namespace obs_track::cli {

// A team scenario for any command but run: prints why and returns false (exit 2). Unless `force`, prints "obs_track COMMAND: ... above the limit ..." and returns false when
// `runs_each` runs of every scenario exceed the limit.
bool within_work_limit(const char* command, const std::vector<Scenario>& scenarios, double runs_each, bool force);

}  // namespace obs_track::cli
