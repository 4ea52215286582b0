#pragma once
// One NLopt solve of an optimising controller, with its outcome as a recorded status rather
// than an exception: the controllers always return an admissible input.

#include <nlopt.hpp>
#include <vector>

#include "obs_track/control/controller.hpp"

namespace obs_track {

// Runs opt from x (which must be admissible). On success, a tolerance stop, the evaluation cap
// or a round-off stop, x is NLopt's best point; on any failure x is reset to `start`. Either way
// x is clamped into [lower, upper] afterwards.
SolverReport solve_keeping_admissible(nlopt::opt& opt, std::vector<double>& x, const std::vector<double>& lower,
                                      const std::vector<double>& upper);

}  // namespace obs_track
