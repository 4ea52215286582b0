#include "command_work_limit.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "obs_track/scenario/scenario_limits.hpp"

namespace obs_track::cli {

double samples_per_run(const Scenario& scenario) {
  return std::floor(scenario.simulation.duration / scenario.simulation.dt) + 1.0;
}

bool within_work_limit(const char* command, const std::vector<Scenario>& scenarios, double runs_each, bool force) {
  double total = 0.0;
  for (const Scenario& s : scenarios) total += runs_each * samples_per_run(s);
  if (force || total <= limits::kMaxSamplesPerCommand) return true;
  char message[400];
  std::snprintf(message, sizeof message,
                "obs_track %s: %.3g runs of %zu scenario(s) are %.3g samples, above the limit of %.3g samples per "
                "command (hours of compute on 2 cores); use fewer seeds or runs, or pass --force to lift the limits",
                command, runs_each * static_cast<double>(scenarios.size()), scenarios.size(), total,
                limits::kMaxSamplesPerCommand);
  std::cerr << message << '\n';
  return false;
}

}  // namespace obs_track::cli
