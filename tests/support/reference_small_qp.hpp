#pragma once
// The small QP solver as it was before its workspaces became fixed-size (math/small_qp.cpp at
// before the solver was rewritten on plain arrays, with dynamic Eigen types), kept verbatim as the reference that the
// allocation-free solver must match to the bit (tests/math/test_small_qp.cpp).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace obs_track::reference {

struct ReferenceQp {
  Eigen::VectorXd weights, target;
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
};

struct ReferenceSolution {
  bool feasible = false;
  Eigen::VectorXd z, multipliers;
  std::vector<bool> active;
  int active_sets_tried = 0;
};

}  // namespace obs_track::reference

namespace obs_track::reference {



// Relative tolerances of the KKT checks: rows are met to rounding of their own size, and a
// multiplier counts as negative only beyond rounding of the largest one.
inline constexpr double kFeasibilityTolerance = 1e-10;
inline constexpr double kMultiplierTolerance = 1e-10;

struct Candidate {
  bool ok = false;
  Eigen::VectorXd z, lambda;
};

// The equality-constrained optimum on `rows`: z = c + W^{-1} G_A^T lambda / 2 with
// (G_A W^{-1} G_A^T) lambda = 2 (h_A - G_A c); rejected when G_A is rank-deficient.
inline Candidate solve_on(const ReferenceQp& p, const std::vector<int>& rows) {
  Candidate out;
  const Eigen::Index n = p.target.size();
  const Eigen::Index k = static_cast<Eigen::Index>(rows.size());
  const Eigen::VectorXd winv = p.weights.cwiseInverse();
  out.lambda = Eigen::VectorXd::Zero(p.G.rows());
  if (k == 0) {
    out.z = p.target;
    out.ok = true;
    return out;
  }
  Eigen::MatrixXd GA(k, n);
  Eigen::VectorXd hA(k);
  for (Eigen::Index r = 0; r < k; ++r) {
    GA.row(r) = p.G.row(rows[static_cast<std::size_t>(r)]);
    hA[r] = p.h[rows[static_cast<std::size_t>(r)]];
  }
  const Eigen::MatrixXd M = GA * winv.asDiagonal() * GA.transpose();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  // Rank test on the pivots of the (positive semi-definite) Gram matrix.
  const Eigen::VectorXd d = ldlt.vectorD();
  const double scale = std::max(1.0, M.diagonal().cwiseAbs().maxCoeff());
  if (ldlt.info() != Eigen::Success || (d.array() <= 1e-12 * scale).any()) return out;
  Eigen::VectorXd lam = ldlt.solve(2.0 * (hA - GA * p.target));
  out.z = p.target + 0.5 * winv.cwiseProduct(GA.transpose() * lam);
  // Iterative refinement: with large multipliers (a relaxed barrier far out of reach, paid for
  // at a high penalty) z is a small difference of large terms, and rounding alone can leave an
  // active bound violated by more than the KKT check's tolerance. Two corrections on the active
  // rows' residual bring it back to rounding of z's own size.
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::VectorXd dlam = ldlt.solve(2.0 * (hA - GA * out.z));
    out.z += 0.5 * winv.cwiseProduct(GA.transpose() * dlam);
    lam += dlam;
  }
  for (Eigen::Index r = 0; r < k; ++r) out.lambda[rows[static_cast<std::size_t>(r)]] = lam[r];
  out.ok = true;
  return out;
}

inline bool satisfies_kkt(const ReferenceQp& p, const Candidate& c) {
  const double lambda_scale = std::max(1.0, c.lambda.cwiseAbs().maxCoeff());
  if ((c.lambda.array() < -kMultiplierTolerance * lambda_scale).any()) return false;
  for (Eigen::Index j = 0; j < p.G.rows(); ++j) {
    const double size = 1.0 + std::abs(p.h[j]) + p.G.row(j).cwiseAbs().dot(c.z.cwiseAbs());
    if (p.G.row(j).dot(c.z) - p.h[j] < -kFeasibilityTolerance * size) return false;
  }
  return true;
}

// Calls visit(rows) for every k-subset of {0..m-1} in lexicographic order until it returns true.
template <class Visit>
inline bool for_each_subset(int m, int k, Visit visit) {
  std::vector<int> rows(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) rows[static_cast<std::size_t>(i)] = i;
  while (true) {
    if (visit(rows)) return true;
    int i = k - 1;
    while (i >= 0 && rows[static_cast<std::size_t>(i)] == m - k + i) --i;
    if (i < 0) return false;
    ++rows[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j) rows[static_cast<std::size_t>(j)] = rows[static_cast<std::size_t>(j - 1)] + 1;
  }
}

inline ReferenceSolution solve(const ReferenceQp& p) {
  assert(p.weights.size() == p.target.size() && p.G.cols() == p.target.size() && p.G.rows() == p.h.size());
  assert((p.weights.array() > 0.0).all());
  ReferenceSolution out;
  const int m = static_cast<int>(p.G.rows());
  const int n = static_cast<int>(p.target.size());
  for (int k = 0; k <= std::min(m, n); ++k) {
    const bool found = for_each_subset(m, k, [&](const std::vector<int>& rows) {
      ++out.active_sets_tried;
      const Candidate c = solve_on(p, rows);
      if (!c.ok || !satisfies_kkt(p, c)) return false;
      out.feasible = true;
      out.z = c.z;
      out.multipliers = c.lambda;
      out.active.assign(static_cast<std::size_t>(m), false);
      for (int r : rows) out.active[static_cast<std::size_t>(r)] = true;
      return true;
    });
    if (found) return out;
  }
  out.z = p.target;
  out.multipliers = Eigen::VectorXd::Zero(m);
  out.active.assign(static_cast<std::size_t>(m), false);
  return out;
}

}  // namespace obs_track::reference
