#pragma once
// A derivative-free minimisation over the unit box [0, 1]^n with NLopt's local methods. The
// distance of a table is a mean over seeds of outcomes that jump when a seed's run changes
// character (a runaway that starts or not), so no gradient exists; the methods offered:
//
//   sbplx       Subplex (NLopt's LN_SBPLX): Nelder-Mead on a sequence of low-dimensional
//               subspaces; made for noisy, discontinuous objectives and steadier than plain
//               Nelder-Mead beyond a few dimensions. The default.
//   bobyqa      Powell's BOBYQA (LN_BOBYQA): a quadratic model in a trust region, the most
//               economical on a smooth objective, misled by jumps; needs at least 2 parameters.
//   neldermead  Nelder-Mead (LN_NELDERMEAD) with NLopt's bound handling.
//
// None draws random numbers: the same objective gives the same sequence of points.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "obs_track/calibration/search_params.hpp"

namespace obs_track::calibration {

struct SearchOutcome {
  std::vector<double> best_unit;
  double best_value = 0;
  int evaluations = 0;
  std::string stop_reason;  // "max_evaluations", "x_tolerance", "converged", "no parameters"
};

// Minimises objective(u) from `start` (each in [0, 1]). With no parameters the objective is
// evaluated once, at the empty point. An exception thrown by the objective stops the search and
// is rethrown.
SearchOutcome minimise(const std::vector<double>& start, const SearchSettings& settings,
                       const std::function<double(const std::vector<double>&)>& objective);

}  // namespace obs_track::calibration
