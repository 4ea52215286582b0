#include "command_work_limit.hpp"

#include <iostream>

#include "obs_track/scenario/run_work.hpp"

namespace obs_track::cli {

bool within_work_limit(const char* command, const std::vector<Scenario>& scenarios, double runs_each, bool force) {
  if (force) return true;
  const std::optional<std::string> problem = work_limit_problem(scenarios, runs_each);
  if (!problem) return true;
  std::cerr << "obs_track " << command << ": " << *problem << '\n';
  return false;
}

}  // namespace obs_track::cli
