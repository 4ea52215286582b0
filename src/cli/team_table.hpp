#pragma once
// `obs_track table` of teams (scenarios with `trackers:`, docs/model/teams.md): every team over
// the seeds, one row of statistics per team of its summary.csv's numeric columns (the team's,
// then tracker<i>_ of every tracker's, empty past a smaller team's last tracker), --runs one row
// per run. A team's run is `obs_track run`'s (the same seed gives the same numbers); there are no
// claims and no paper's columns for a team.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"

namespace obs_track::cli {

struct TeamTableRequest {
  const std::vector<std::string>* paths = nullptr;  // as given, for the rows
  const std::vector<Scenario>* scenarios = nullptr;  // every one a team
  const std::vector<std::uint64_t>* seeds = nullptr;
  std::string seeds_text;  // --seeds as given
  int jobs = 0;
  std::string out_csv, markdown, runs_csv;
  std::filesystem::path spill;  // where the runs' records wait for the statistics (a nameless file)
};

// Runs and writes the table; returns the exit code (kExitRunFailed when a run failed). Throws
// io::WriteError when an output or the records cannot be written (nothing is then published).
int run_team_table(const TeamTableRequest& request);

}  // namespace obs_track::cli
