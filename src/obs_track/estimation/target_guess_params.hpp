#pragma once
// Where an estimator of the target starts (the estimation.target_* sections' initial_position and
// initial_velocity), declared once for every one: the target's estimated position and velocity
// at t = 0, absolute; whatever else it estimates starts at 0.

#include <array>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct TargetInitialGuess {
  std::array<double, 2> position{0.0, 0.0};  // m, absolute
  std::array<double, 2> velocity{0.0, 0.0};  // m/s
};

template <class Keys>
void declare_keys(Keys& keys, TargetInitialGuess& g) {
  keys.reals("initial_position", g.position, KeyRange::within(1e6, "m: a thousand kilometres from the origin"), "m",
             "[q_x, q_y]: the target's estimated position at t = 0 (absolute)");
  keys.reals("initial_velocity", g.velocity, KeyRange::within(100.0, "m/s: far beyond any swimmer"), "m/s",
             "[v_x, v_y]: the target's estimated velocity at t = 0");
}

}  // namespace obs_track
