#pragma once
// The run's length and sample period (simulation section) and their keys, declared once. That
// the duration is a whole number of steps, and the samples' work limit (scenario_limits.hpp),
// are checks after reading.

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct SimulationParams {
  double duration = 250.0;  // s
  double dt = 0.2;          // s, control and estimation period (5 Hz)
};

template <class Keys>
void declare_keys(Keys& keys, SimulationParams& p) {
  keys.real("duration", p.duration,
            KeyRange::positive.at_most(1e7, "s: 116 days; the limit on samples per run refuses most of it already"), "s",
            "length of the run; samples at t = 0, dt, ..., duration");
  keys.real("dt", p.dt, KeyRange::positive.at_most(3600.0, "s: a control period of an hour; at most the duration too"),
            "s", "control and estimation period (5 Hz); duration must be a whole multiple");
}

}  // namespace obs_track
