#pragma once
// An exact solver for the small QPs of the multi-barrier CBF filter:
//
//   minimise  sum_i w_i (z_i - c_i)^2   subject to  G z >= h,
//
// with w_i > 0 (strictly convex, so the optimum is unique when the set is non-empty) and few
// variables and rows (2 inputs plus a slack per soft barrier; a row per barrier and per bound).
// It enumerates active sets by increasing size and returns the first whose equality-constrained
// optimum satisfies the KKT conditions (primal feasibility, multipliers >= 0). For a strictly
// convex QP that point is the global optimum, and by Caratheodory some KKT multiplier vector has
// linearly independent support, so skipping rank-deficient sets loses nothing: the answer is
// exact up to rounding, with no iterations. The cost is at most sum_k C(m, k) small solves
// (247 for 6 variables and 8 rows); only degenerate or infeasible problems get near it.

//
// Every matrix and vector has its storage inside the object (Eigen types of dynamic size and a
// fixed largest size), so neither building a problem nor solving it allocates: the filters
// solve one or more of these at every control step.

#include <Eigen/Core>
#include <array>

namespace obs_track {

// The largest problem the CBF filter builds: a variable per input and a slack per barrier (the
// fallback relaxes every hard observability barrier, so every barrier can have one), a row per
// barrier and two per input bound. The composition root (sim/build_parts.cpp) checks at compile
// time that the registered vehicles and barriers fit: the most inputs of a vehicle plus the
// number of barriers variables, the barriers plus twice the inputs rows; the filter refuses a
// list that does not (never a write past the end). Rows are held in 32-bit masks.
inline constexpr int kSmallQpMaxVariables = 14;
inline constexpr int kSmallQpMaxRows = 18;
static_assert(kSmallQpMaxRows <= 32, "the enumeration holds sets of rows in unsigned masks");

using SmallQpVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kSmallQpMaxVariables, 1>;
using SmallQpRowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kSmallQpMaxRows, 1>;
using SmallQpMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kSmallQpMaxRows, kSmallQpMaxVariables>;

struct SmallQp {
  SmallQpVector weights;  // w_i > 0
  SmallQpVector target;   // c
  SmallQpMatrix G;        // rows: constraints g_j . z >= h_j
  SmallQpRowVector h;
};

struct SmallQpSolution {
  bool feasible = false;          // false: no z satisfies G z >= h (z is then meaningless)
  SmallQpVector z;
  SmallQpRowVector multipliers;   // lambda_j >= 0, zero off the active set
  std::array<bool, kSmallQpMaxRows> active{};  // rows in the optimal active set
  int active_sets_tried = 0;
};

SmallQpSolution solve(const SmallQp& problem);

}  // namespace obs_track
