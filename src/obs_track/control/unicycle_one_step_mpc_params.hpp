#pragma once
// The unicycle's one-step MPC (min ||tau_e(t + dt)||^2 over the turn rate) and its keys
// (controller.one_step_mpc), declared once. The grid's size is a work limit
// (scenario_limits.hpp, a check after reading).

#include <climits>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct OneStepMpcParams {
  int turn_rate_grid = 41;            // coarse grid over [-u2max, u2max] before refinement
  double turn_rate_tolerance = 1e-9;  // rad/s, golden-section bracket width
};

template <class Keys>
void declare_keys(Keys& keys, OneStepMpcParams& p) {
  keys.integer("turn_rate_grid", p.turn_rate_grid, 3, INT_MAX, "points",
               "points of the coarse grid over [-turn_rate_max, turn_rate_max] before refining");
  keys.real("turn_rate_tolerance", p.turn_rate_tolerance,
            KeyRange::between(1e-12, 1.0,
                              "rad/s: the golden-section bracket cannot shrink below the spacing of doubles near the "
                              "turn rates; a bracket of 1 rad/s ends the search before it starts"),
            "rad/s", "width of the golden-section bracket that ends the turn-rate search");
}

}  // namespace obs_track
