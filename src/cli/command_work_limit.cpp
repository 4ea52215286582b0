#include "command_work_limit.hpp"

#include <iostream>
#include <string_view>

#include "obs_track/scenario/run_work.hpp"

namespace obs_track::cli {

bool within_work_limit(const char* command, const std::vector<Scenario>& scenarios, double runs_each, bool force) {
  // `run`, `table` and `bench` run a team (docs/model/teams.md); the sweep's and the
  // calibration's outputs are one tracker's.
  const std::string_view c(command);
  if (c != "run" && c != "bench" && c != "table") {
    for (const Scenario& s : scenarios) {
      if (!s.is_team()) continue;
      std::cerr << "obs_track " << command << ": " << s.source_path
                << ": a team scenario (trackers:) runs with `obs_track run` or `obs_track table`; " << command
                << " runs one tracker\n";
      return false;
    }
  }
  if (force) return true;
  const std::optional<std::string> problem = work_limit_problem(scenarios, runs_each);
  if (!problem) return true;
  std::cerr << "obs_track " << command << ": " << *problem << '\n';
  return false;
}

}  // namespace obs_track::cli
