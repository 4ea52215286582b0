#include "obs_track/sweep/team_outcome.hpp"

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/sim/metrics.hpp"

namespace obs_track::sweep {

TeamOutcome run_team_outcome(const Scenario& scenario, TeamSink& sink) {
  TeamOutcome out;
  try {
    TeamResult r = run_team(scenario, sink);
    for (const RunResult& t : r.trackers) check_finite(t.metrics, t.labels.barrier_names);
    out.result = std::move(r);
  } catch (const io::WriteError&) {
    throw;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace obs_track::sweep
