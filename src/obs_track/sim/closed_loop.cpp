#include "obs_track/sim/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "obs_track/sim/tracker_loop.hpp"
#include "obs_track/sim/wall_clock.hpp"

namespace obs_track {

using Clock = std::chrono::steady_clock;

RunResult run_closed_loop(const Scenario& sc, SampleSink& sink) {
  if (sc.is_team()) {
    throw std::invalid_argument("a team scenario (trackers:) runs as a team (run_team, sim/team_record.hpp), "
                                "not as one tracker");
  }
  const Clock::time_point run_start = Clock::now();
  TrackerLoop loop(sc, run_start);
  // The sink's own time (formatting and writing the timeseries) is output, not the run's cost.
  Clock::time_point t0 = Clock::now();
  sink.begin(loop.labels());
  loop.add_output_seconds(seconds_since(t0));
  const long samples = loop.samples();
  for (long k = 0; k <= samples; ++k) {
    loop.sense(k);
    loop.decide(k);
    t0 = Clock::now();
    sink.add(loop.sample());
    loop.add_output_seconds(seconds_since(t0));
    if (k == samples) break;
    loop.advance(k);
  }
  return loop.finish();
}

RunRecord run_closed_loop(const Scenario& sc) {
  CollectingSink sink;
  sink.samples.reserve(static_cast<std::size_t>(std::lround(sc.simulation.duration / sc.simulation.dt) + 1));
  RunResult result = run_closed_loop(sc, sink);
  RunRecord record;
  record.labels = std::move(result.labels);
  record.samples = std::move(sink.samples);
  record.timings = result.timings;
  record.integrator = result.integrator;
  record.health = result.health;
  return record;
}

}  // namespace obs_track
