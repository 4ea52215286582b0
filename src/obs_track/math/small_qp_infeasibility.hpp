#pragma once
// A certificate that the small QP (math/small_qp.hpp) has no solution, checked before its
// active-set enumeration, which otherwise tries every active set before it can say so (93 sets
// with 3 variables and 8 rows, the filter's infeasible steps: issue 15).
//
// The enumeration accepts a point only if every row holds to its KKT tolerance:
//   g_j . z - h_j >= -tau (1 + |h_j| + |g_j| . |z|),   tau = 1e-10.
// Rows that are a single +-1 on one variable (the input box) then bound that variable to its
// interval widened by tau-sized terms, Z. For any weights y >= 0 on the rows that involve only
// such bounded variables, every accepted point satisfies
//   (sum_j y_j g_j) . z - sum_j y_j h_j >= -tau sum_j y_j (1 + |h_j| + |g_j| . |z|) >= -tau T,
// with T the sum's bound over Z. So if max over Z of the left-hand side, U, is below -tau T, no
// active set can pass and the enumeration's verdict is "infeasible" for certain. The test asks
// for U < -1e-6 T: far beyond tau, and beyond the rounding of computing U (a few dozen
// operations on terms of size T), so the verdict holds for the computed values too. The weights
// y are a heuristic (one row, or the best mix of two over Z's corners); a wrong guess only means
// no certificate, and the enumeration then decides as before.

#include "obs_track/math/small_qp.hpp"

namespace obs_track {

// True when no point can pass the KKT check of solve(problem)'s enumeration: solve() would try
// every active set and report infeasible.
bool certainly_infeasible(const SmallQp& problem);

}  // namespace obs_track
