#pragma once
// What can be decided about the small QP (math/small_qp.hpp) before its active-set enumeration,
// to the same verdict and the same solution: the enumeration tries every active set
// before it can say "infeasible" (93 sets with 3 variables and 8 rows, the several-barrier
// filter's infeasible steps), and tries sets that can never pass.
//
// The enumeration accepts a point only if every row holds to its KKT tolerance:
//   g_j . z - h_j >= -tau (1 + |h_j| + |g_j| . |z|),   tau = 1e-10.
// Rows that are a single +-1 on one variable (the input box) then bound that variable to its
// interval widened by tau-sized terms, Z. Two conclusions follow for rows that involve only such
// bounded variables:
//
// - Infeasible. For any weights y >= 0 on those rows, every accepted point satisfies
//     (sum_j y_j g_j) . z - sum_j y_j h_j >= -tau sum_j y_j (1 + |h_j| + |g_j| . |z|) >= -tau T,
//   T the sum's bound over Z. If max over Z of the left-hand side, U, is below -1e-6 T (far
//   beyond tau, and beyond the rounding of computing U: a few dozen operations on terms of size
//   T), no active set can pass, and the enumeration would end with "infeasible". The weights
//   are a heuristic (one row, or the best mix of two over Z's corners): a wrong guess only means
//   no certificate, and the enumeration decides as before.
// - Never active. A hard row whose least value over Z exceeds 1e-3 of its size cannot be in the
//   active set of an accepted point: the candidate of a set holding it meets that row with
//   equality (to the rounding the solver's refinement leaves), and an accepted point lies in Z.
//   The enumeration may skip such sets.
//
// - Must be active. A soft row j (bounded variables and a slack column of its own, whose target is
//   0) that cannot hold anywhere in Z with its slack at 0, by the certificate's margin: a set
//   without j leaves the slack at exactly 0 (its column is zero in every row of the set, so the
//   candidate keeps the target there), so its candidate misses row j and cannot pass. The
//   enumeration may skip every set that lacks such a row (the relaxed problems of the
//   several-barrier filter, whose relaxed rows are out of reach of the box).
//
// And one fact about the box itself: a set holding both bounds of one variable (rows +e_i and
// -e_i) has a singular Gram matrix whose two rows are exact negatives of each other, which the
// solver's rank test always rejects; the enumeration may skip those sets too.
//
// Skipped sets are still counted (SmallQpSolution::active_sets_tried is the enumeration's
// position), and tests/math/test_small_qp.cpp checks the solver with the screen against the
// former solver without it, to the bit, on tens of thousands of problems built on the edge.

#include <array>

#include "obs_track/math/small_qp.hpp"

namespace obs_track {

struct SmallQpScreen {
  bool infeasible = false;                          // certainly: no active set can pass
  std::array<bool, kSmallQpMaxRows> never_active{};  // rows no passing set can hold
  std::array<int, kSmallQpMaxRows> opposite{};       // the row that is this box row's exact negation, or -1
  std::array<bool, kSmallQpMaxRows> must_be_active{};  // rows every passing set holds (below)
};

SmallQpScreen screen(const SmallQp& problem);

// The same problem on plain arrays (row-major G, as the solver holds it): screen(problem) is
// screen(rows) of its values; the solver screens its own copy without reading the Eigen storage
// again.
struct SmallQpRows {
  int n = 0, m = 0;  // variables, rows
  const double* weights = nullptr;
  const double* target = nullptr;
  const double (*G)[kSmallQpMaxVariables] = nullptr;  // G[j][i]
  const double* h = nullptr;
};

SmallQpScreen screen(const SmallQpRows& problem);

// screen(problem).infeasible.
bool certainly_infeasible(const SmallQp& problem);

}  // namespace obs_track
