#pragma once
// The CBF filter core's tunables (control/cbf_filter.hpp) and their keys (filter.solver),
// declared once. The grid and SLSQP apply only where some condition is curved in the input;
// affine conditions are solved exactly. The grid's size and the evaluation cap are work limits
// (scenario_limits.hpp, checks after reading).

#include <array>
#include <climits>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// How the CBF filter's objective weighs a change of each input.
enum class InputWeighting {
  unit,  // ||u - u_nom||^2 in the inputs' own units (the unicycle's default, paper Eq. 17)
  box,   // sum_i ((u_i - u_nom_i) / max|bound_i|)^2 (the glider's default: its inputs differ in scale)
};
inline constexpr std::array kInputWeightings{InputWeighting::unit, InputWeighting::box};
const char* to_string(InputWeighting);

struct CbfSolverParams {
  InputWeighting weighting = InputWeighting::unit;  // glider default: box
  int grid = 48;                 // intervals of the grid over each curved input (grid + 1 points and the nominal)
  int max_evaluations = 200;     // SLSQP's cap per polish
  double tolerance = 1e-10;      // SLSQP's relative step tolerance, and its constraint tolerance per unit of the row
  double fallback_penalty = 1e6; // penalty on a given-up hard barrier's slack (in units of its reach)
  double met_tolerance = 1e-9;   // relative: a condition counts as met at residual >= -met_tolerance * its size
  // A single hard curved barrier whose SLSQP polish fails: try the grid-then-polish solve before
  // the linearised point and the box maximiser (which can be far from the nominal). Off (the
  // default) is the fallback of the two filters this core replaced, so that the refactor stays
  // within the golden policy; on, Table II's claim G2 rose from 76 to 81 of 100 seeds
  // (docs/model/barriers.md): a behaviour change, measured, left for the user to choose.
  bool grid_on_solver_error = false;
};

template <class Keys>
void declare_keys(Keys& keys, CbfSolverParams& p) {
  keys.choice("weighting", p.weighting, kInputWeightings,
              "how the objective weighs an input's change: unit (in its own units, paper Eq. 17) or box (divided by "
              "its largest bound; for inputs of different scales)");
  keys.integer("grid", p.grid, 1, INT_MAX, "intervals",
               "intervals of the grid over each input a condition is curved in, before SLSQP polishes the best point");
  keys.integer("max_evaluations", p.max_evaluations, 1, INT_MAX, "-", "most SLSQP evaluations per polish");
  keys.real("tolerance", p.tolerance,
            KeyRange::between(1e-15, 1e-2,
                              "relative: below double precision SLSQP cannot meet it and runs to max_evaluations; "
                              "above 1 % it stops far from the optimum"),
            "-", "SLSQP's relative step tolerance, and its constraint tolerance per unit of the row");
  keys.boolean("grid_on_solver_error", p.grid_on_solver_error,
               "a single curved barrier whose SLSQP polish fails is re-solved on the grid before the box maximiser "
               "is applied; false keeps the original fallback");
  keys.real("fallback_penalty", p.fallback_penalty,
            KeyRange::positive.at_most(1e12, "beyond it the QP's rows lose their digits to the slack's weight"), "-",
            "penalty on the slack of a hard barrier given up on an infeasible step, in units of its reach");
}

}  // namespace obs_track
