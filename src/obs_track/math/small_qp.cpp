#include "obs_track/math/small_qp.hpp"

#include "obs_track/math/small_qp_screen.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>

namespace obs_track {

namespace {

// Relative tolerances of the KKT checks: rows are met to rounding of their own size, and a
// multiplier counts as negative only beyond rounding of the largest one.
constexpr double kFeasibilityTolerance = 1e-10;
constexpr double kMultiplierTolerance = 1e-10;

// The active set's size is at most the number of variables.
using ActiveMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kSmallQpMaxVariables, kSmallQpMaxVariables>;
using ActiveRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kSmallQpMaxVariables, kSmallQpMaxVariables>;
using ActiveVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kSmallQpMaxVariables, 1>;

struct Subset {
  std::array<int, kSmallQpMaxVariables> rows{};
  int size = 0;
};

struct Candidate {
  bool ok = false;
  SmallQpVector z;
  SmallQpRowVector lambda;
};

// GA x and GA^T y with the arithmetic of Eigen 3.4's matrix-vector kernels, which `GA * x` and
// `GA.transpose() * y` call for these dynamic sizes (Eigen/src/Core/products/GeneralMatrixVector.h,
// SSE2 packets of two doubles, no FMA), without their dispatch, which cost more than the sums at
// these sizes (issue 15). Column-major GA x: each row's sum from 0, column by column, added to the
// zeroed result; a single row is an inner product from its first term, which gives the same
// number. Row-major GA^T y: per output, the even and the odd terms summed apart from 0 (the two
// lanes), the lanes added, then the last term of an odd count, added to the zeroed result.
// tests/math/test_small_qp.cpp checks the solver against the former one to the bit.
ActiveVector times(const ActiveRows& GA, const SmallQpVector& x) {
  const Eigen::Index k = GA.rows(), n = GA.cols();
  ActiveVector r(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    double c = 0.0;
    for (Eigen::Index l = 0; l < n; ++l) c += GA(i, l) * x[l];
    r[i] = c * 1.0 + 0.0;
  }
  return r;
}

SmallQpVector transpose_times(const ActiveRows& GA, const ActiveVector& y) {
  const Eigen::Index k = GA.rows(), n = GA.cols();
  SmallQpVector r(n);
  for (Eigen::Index l = 0; l < n; ++l) {
    double even = 0.0, odd = 0.0;
    Eigen::Index j = 0;
    for (; j + 2 <= k; j += 2) {
      even = GA(j, l) * y[j] + even;
      odd = GA(j + 1, l) * y[j + 1] + odd;
    }
    double c = even + odd;
    for (; j < k; ++j) c += GA(j, l) * y[j];
    r[l] = 1.0 * c + 0.0;
  }
  return r;
}

// The equality-constrained optimum on `rows`: z = c + W^{-1} G_A^T lambda / 2 with
// (G_A W^{-1} G_A^T) lambda = 2 (h_A - G_A c); rejected when G_A is rank-deficient. The same
// operations, in the same order, as the solver's former dynamic-size version (the results
// are bit-identical to it: tests/math/test_small_qp.cpp).
void solve_on(const SmallQp& p, const SmallQpVector& winv, const Subset& rows, Candidate& out) {
  out.ok = false;
  const Eigen::Index n = p.target.size();
  const Eigen::Index k = rows.size;
  out.lambda.setZero(p.G.rows());
  if (k == 0) {
    out.z = p.target;
    out.ok = true;
    return;
  }
  ActiveRows GA(k, n);
  ActiveVector hA(k);
  for (Eigen::Index r = 0; r < k; ++r) {
    GA.row(r) = p.G.row(rows.rows[static_cast<std::size_t>(r)]);
    hA[r] = p.h[rows.rows[static_cast<std::size_t>(r)]];
  }
  const ActiveMatrix M = GA * winv.asDiagonal() * GA.transpose();
  Eigen::LDLT<ActiveMatrix> ldlt(M);
  // Rank test on the pivots of the (positive semi-definite) Gram matrix.
  const ActiveVector d = ldlt.vectorD();
  const double scale = std::max(1.0, M.diagonal().cwiseAbs().maxCoeff());
  if (ldlt.info() != Eigen::Success || (d.array() <= 1e-12 * scale).any()) return;
  ActiveVector lam = ldlt.solve(2.0 * (hA - times(GA, p.target)));
  out.z = p.target + 0.5 * winv.cwiseProduct(transpose_times(GA, lam));
  // Iterative refinement: with large multipliers (a relaxed barrier far out of reach, paid for
  // at a high penalty) z is a small difference of large terms, and rounding alone can leave an
  // active bound violated by more than the KKT check's tolerance. Two corrections on the active
  // rows' residual bring it back to rounding of z's own size.
  for (int pass = 0; pass < 2; ++pass) {
    const ActiveVector dlam = ldlt.solve(2.0 * (hA - times(GA, out.z)));
    out.z += 0.5 * winv.cwiseProduct(transpose_times(GA, dlam));
    lam += dlam;
  }
  for (Eigen::Index r = 0; r < k; ++r) out.lambda[rows.rows[static_cast<std::size_t>(r)]] = lam[r];
  out.ok = true;
}

bool satisfies_kkt(const SmallQp& p, const Candidate& c) {
  const double lambda_scale = std::max(1.0, c.lambda.cwiseAbs().maxCoeff());
  if ((c.lambda.array() < -kMultiplierTolerance * lambda_scale).any()) return false;
  for (Eigen::Index j = 0; j < p.G.rows(); ++j) {
    const double residual = p.G.row(j).dot(c.z) - p.h[j];
    // A row met outright passes whatever its size (the tolerance is negative): its size is
    // needed only for a row missed.
    if (residual >= 0.0) continue;
    const double size = 1.0 + std::abs(p.h[j]) + p.G.row(j).cwiseAbs().dot(c.z.cwiseAbs());
    if (residual < -kFeasibilityTolerance * size) return false;
  }
  return true;
}

// Calls visit(rows) for every k-subset of {0..m-1} in lexicographic order until it returns true.
template <class Visit>
bool for_each_subset(int m, int k, Visit visit) {
  Subset s;
  s.size = k;
  auto& rows = s.rows;
  for (int i = 0; i < k; ++i) rows[static_cast<std::size_t>(i)] = i;
  while (true) {
    if (visit(s)) return true;
    int i = k - 1;
    while (i >= 0 && rows[static_cast<std::size_t>(i)] == m - k + i) --i;
    if (i < 0) return false;
    ++rows[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j) rows[static_cast<std::size_t>(j)] = rows[static_cast<std::size_t>(j - 1)] + 1;
  }
}

// A set holding a never-active row, or both bounds of one variable: the screen's sets whose
// candidate cannot pass (math/small_qp_screen.hpp).
bool cannot_pass(const SmallQpScreen& sieve, const Subset& rows) {
  unsigned held = 0;
  for (int r = 0; r < rows.size; ++r) held |= 1u << rows.rows[static_cast<std::size_t>(r)];
  for (int r = 0; r < rows.size; ++r) {
    const int j = rows.rows[static_cast<std::size_t>(r)];
    if (sieve.never_active[static_cast<std::size_t>(j)]) return true;
    const int o = sieve.opposite[static_cast<std::size_t>(j)];
    if (o >= 0 && (held >> o) & 1u) return true;
  }
  return false;
}

}  // namespace

SmallQpSolution solve(const SmallQp& p) {
  assert(p.weights.size() == p.target.size() && p.G.cols() == p.target.size() && p.G.rows() == p.h.size());
  assert((p.weights.array() > 0.0).all());
  SmallQpSolution out;
  const int m = static_cast<int>(p.G.rows());
  const int n = static_cast<int>(p.target.size());
  // What the screen decides before the enumeration (math/small_qp_screen.hpp): an infeasible
  // problem has no passing active set, so the enumeration below would try them all (its count
  // is reported all the same) and end as this does; and sets that cannot pass are skipped.
  const SmallQpScreen sieve = screen(p);
  if (sieve.infeasible) {
    long sets = 0, binomial = 1;
    for (int k = 0; k <= std::min(m, n); ++k) {
      sets += binomial;
      binomial = binomial * (m - k) / (k + 1);
    }
    out.active_sets_tried = static_cast<int>(sets);
    out.z = p.target;
    out.multipliers = SmallQpRowVector::Zero(m);
    out.active.fill(false);
    return out;
  }
  const SmallQpVector winv = p.weights.cwiseInverse();
  Candidate c;
  for (int k = 0; k <= std::min(m, n); ++k) {
    const bool found = for_each_subset(m, k, [&](const Subset& rows) {
      ++out.active_sets_tried;
      if (cannot_pass(sieve, rows)) return false;
      solve_on(p, winv, rows, c);
      if (!c.ok || !satisfies_kkt(p, c)) return false;
      out.feasible = true;
      out.z = c.z;
      out.multipliers = c.lambda;
      out.active.fill(false);
      for (int r = 0; r < rows.size; ++r) out.active[static_cast<std::size_t>(rows.rows[static_cast<std::size_t>(r)])] = true;
      return true;
    });
    if (found) return out;
  }
  out.z = p.target;
  out.multipliers = SmallQpRowVector::Zero(m);
  out.active.fill(false);
  return out;
}

}  // namespace obs_track
