#pragma once
// A team's run (sim/team_record.hpp) as the commands that run many take it (`obs_track table`,
// `obs_track sweep`): its result, every tracker's numbers finite as `obs_track run` promises, or
// why it failed. A run that fails is a row of the tables, not the command's failure.

#include <optional>
#include <string>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/team_record.hpp"

namespace obs_track::sweep {

struct TeamOutcome {
  std::optional<TeamResult> result;  // empty when the run failed
  std::string error;                 // why it failed
};

// Runs `scenario` (a team) into `sink`. io::WriteError (the sink's files) is not the run's
// failure and propagates: the run stays unfinished, as a tracker's does.
TeamOutcome run_team_outcome(const Scenario& scenario, TeamSink& sink);

}  // namespace obs_track::sweep
