#pragma once
// The unicycle's input bounds (vehicle section of a unicycle scenario) and their keys, declared
// once for the reader, the writer and the reference (scenario/declare_keys.md says how).

#include <numbers>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct UnicycleParams {
  double speed_max = 0.3;                         // |v| <= 0.3 m/s, reversing allowed
  double turn_rate_max = std::numbers::pi / 4.0;  // |u2| <= pi/4 rad/s
  double accel_max = 0.3;                         // |u1| <= 0.3 m/s^2
};

template <class Keys>
void declare_keys(Keys& keys, UnicycleParams& p) {
  keys.real("speed_max", p.speed_max, KeyRange::positive.at_most(100.0, "m/s: a hundred metres a second is no tracker"),
            "m/s", "bound on |v|; reversing is allowed");
  keys.real("turn_rate_max", p.turn_rate_max,
            KeyRange::positive.at_most(100.0, "rad/s: three turns a sample at 5 Hz, beyond what a sampled controller steers"),
            "rad/s", "bound on |u2| = |dpsi/dt|; pi/4");
  keys.real("accel_max", p.accel_max, KeyRange::positive.at_most(1000.0, "m/s^2: a hundred g"), "m/s^2",
            "bound on |u1| = |dv/dt|");
}

}  // namespace obs_track
