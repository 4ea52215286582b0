#pragma once
// The unicycle's one-step MPC (min ||tau_e(t + dt)||^2 over the turn rate) and its keys
// (controller.one_step_mpc), declared once. The grid's size is a work limit
// (scenario_limits.hpp, a check after reading).

#include <array>
#include <climits>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// How the bracket around the grid's best turn rate is refined. golden_section shrinks it by
// 0.618 per evaluation (about 40 evaluations to 1e-9 rad/s); brent (Brent's minimiser: a
// parabola through the three best points, golden-section steps where the parabola is not to be
// trusted) starts from the grid's best point and its cost and needs far fewer on this smooth
// cost. Both stop at the same bracket width and return the least cost they evaluated.
enum class TurnRateSearch { golden_section, brent };
inline constexpr std::array kTurnRateSearches{TurnRateSearch::golden_section, TurnRateSearch::brent};
const char* to_string(TurnRateSearch search);

struct OneStepMpcParams {
  int turn_rate_grid = 41;            // coarse grid over [-u2max, u2max] before refinement
  double turn_rate_tolerance = 1e-9;  // rad/s, width of the refined bracket
  TurnRateSearch turn_rate_search = TurnRateSearch::brent;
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
  keys.choice("turn_rate_search", p.turn_rate_search, kTurnRateSearches,
              "refinement of the grid's best bracket: golden_section (shrink by 0.618 per evaluation) or brent "
              "(parabolic steps from the grid's best point, golden-section where they are not trusted; fewer "
              "evaluations to the same bracket width)");
}

}  // namespace obs_track
