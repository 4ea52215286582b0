#pragma once
// The small QP's linear algebra (math/small_qp.cpp) on plain arrays, with the arithmetic of the
// Eigen 3.4 code it replaces: `Eigen::LDLT` of a Gram matrix of at most 8 x 8 and its
// solve, operation for operation and in the same order of sums, so that every result is the same
// double. At these sizes Eigen's dynamic-size dispatch cost far more than the arithmetic.
//
// What Eigen does, and these functions repeat (SSE2, packets of two doubles, no FMA):
// - the factorisation (Cholesky/LDLT.h, ldlt_inplace<Lower>::unblocked): at step k the largest
//   remaining diagonal (first of equals) is swapped to k, only the lower triangle is touched;
//   the pivot is updated by the inner product of row k with D times row k (summed from its first
//   term), the column below it by a matrix-vector product (each row summed from 0, then
//   subtracted; a single row is an inner product from its first term), then divided by the pivot;
// - the solve (LDLT::_solve_impl_transposed): the transpositions, the unit-lower solve (column
//   by column, skipping a zero), the division by D (zero where |D| is not above DBL_MIN), the
//   unit-upper solve with the transposed factor, whose dot products are Eigen's vectorised sum
//   (lane_sum), and the transpositions back.
// tests/math/test_small_qp.cpp checks the solver built on them against the Eigen one to the bit.

#include <cmath>
#include <limits>
#include <utility>

namespace obs_track {

inline constexpr int kSmallLdltMax = 8;

// Eigen 3.4's vectorised sum of t[0..r-1] (r >= 1) for a product of two contiguous vectors of
// dynamic size (Core/Redux.h, LinearVectorizedTraversal): two packets of two lanes, added
// pairwise, the lanes added, then the odd term.
inline double lane_sum(const double* t, int r) {
  if (r < 2) return t[0];
  const int aligned = (r / 2) * 2, aligned2 = (r / 4) * 4;
  double p0a = t[0], p0b = t[1];
  if (aligned > 2) {
    double p1a = t[2], p1b = t[3];
    for (int i = 4; i < aligned2; i += 4) {
      p0a = p0a + t[i];
      p0b = p0b + t[i + 1];
      p1a = p1a + t[i + 2];
      p1b = p1b + t[i + 3];
    }
    p0a = p0a + p1a;
    p0b = p0b + p1b;
    if (aligned > aligned2) {
      p0a = p0a + t[aligned2];
      p0b = p0b + t[aligned2 + 1];
    }
  }
  double res = p0a + p0b;
  for (int i = aligned; i < r; ++i) res = res + t[i];
  return res;
}

struct SmallLdlt {
  int size = 0;
  double a[kSmallLdltMax][kSmallLdltMax];  // a[i][j], i >= j: L below the diagonal, D on it
  int transpositions[kSmallLdltMax];
  // Set by factorise: a transposition is not the identity; every pivot is above DBL_MIN (the
  // threshold was, so the solve's pseudo-inverse of D is its inverse). The solve then skips what
  // cannot change a value.
  bool permuted = false;
  bool invertible = false;
};

// Factorises the lower triangle already in f.a (N = f.size rows). Returns false, leaving f partly
// factorised, at the first pivot d <= threshold or one that is not a finite number: the caller's
// rank test rejects the first (Eigen's later pivots cannot bring back a pivot already small), and
// hands the second to Eigen.
enum class LdltOutcome { factorised, small_pivot, not_finite };

// (And b <- M^{-1} b with the factorisation, b of N = f.size entries: solve_in_place.) Both are
// templates on the size, so that the loops unroll: the QP calls them for every active set.

template <int N>
inline LdltOutcome factorise(SmallLdlt& f, double threshold) {
  constexpr int n = N;
  auto& a = f.a;
  f.permuted = false;
  f.invertible = false;
  if constexpr (n <= 1) {
    f.transpositions[0] = 0;
    if (n == 1) {
      if (!std::isfinite(a[0][0])) return LdltOutcome::not_finite;
      if (a[0][0] <= threshold) return LdltOutcome::small_pivot;
    }
    f.invertible = threshold >= std::numeric_limits<double>::min();
    return LdltOutcome::factorised;
  }
  double temp[kSmallLdltMax];
  for (int k = 0; k < n; ++k) {
    // The largest remaining diagonal, the first of equals (Eigen's maxCoeff visitor).
    int biggest = k;
    double largest = std::abs(a[k][k]);
    for (int i = k + 1; i < n; ++i) {
      const double v = std::abs(a[i][i]);
      if (v > largest) {
        largest = v;
        biggest = i;
      }
    }
    f.transpositions[k] = biggest;
    if (biggest != k) {
      f.permuted = true;
      for (int j = 0; j < k; ++j) std::swap(a[k][j], a[biggest][j]);
      for (int i = biggest + 1; i < n; ++i) std::swap(a[i][k], a[i][biggest]);
      std::swap(a[k][k], a[biggest][biggest]);
      for (int i = k + 1; i < biggest; ++i) std::swap(a[i][k], a[biggest][i]);
    }
    if (k > 0) {
      for (int j = 0; j < k; ++j) temp[j] = a[j][j] * a[k][j];
      double dot = a[k][0] * temp[0];
      for (int j = 1; j < k; ++j) dot = dot + a[k][j] * temp[j];
      a[k][k] = a[k][k] - dot;
      const int rs = n - k - 1;
      if (rs == 1) {
        // Eigen's matrix-vector product falls back to an inner product for one row.
        double c = a[k + 1][0] * temp[0];
        for (int j = 1; j < k; ++j) c = c + a[k + 1][j] * temp[j];
        a[k + 1][k] = a[k + 1][k] - c;
      } else {
        for (int i = k + 1; i < n; ++i) {
          double c = 0.0;
          for (int j = 0; j < k; ++j) c = c + a[i][j] * temp[j];
          a[i][k] = a[i][k] - c;
        }
      }
    }
    const double pivot = a[k][k];
    if (!std::isfinite(pivot)) return LdltOutcome::not_finite;
    if (pivot <= threshold) return LdltOutcome::small_pivot;
    for (int i = k + 1; i < n; ++i) a[i][k] = a[i][k] / pivot;
  }
  f.invertible = threshold >= std::numeric_limits<double>::min();
  return LdltOutcome::factorised;
}

template <int N>
inline void solve_in_place(const SmallLdlt& f, double* b) {
  constexpr int n = N;
  const auto& a = f.a;
  if (f.permuted)
    for (int k = 0; k < n; ++k)
      if (f.transpositions[k] != k) std::swap(b[k], b[f.transpositions[k]]);
  // L (unit lower), column by column; Eigen skips a zero right-hand side entry.
  for (int i = 0; i < n; ++i) {
    const double bi = b[i];
    if (bi != 0.0)
      for (int r = i + 1; r < n; ++r) b[r] = b[r] - bi * a[r][i];
  }
  // D's pseudo-inverse.
  if (f.invertible) {
    for (int i = 0; i < n; ++i) b[i] = b[i] / a[i][i];
  } else {
    for (int i = 0; i < n; ++i) {
      if (std::abs(a[i][i]) > std::numeric_limits<double>::min())
        b[i] = b[i] / a[i][i];
      else
        b[i] = 0.0;
    }
  }
  // L^T (unit upper), from the last row up; each row's dot product as Eigen's vectorised sum.
  double t[kSmallLdltMax];
  for (int k = 1; k < n; ++k) {
    const int i = n - k - 1, s = i + 1;
    for (int j = 0; j < k; ++j) t[j] = a[s + j][i] * b[s + j];
    b[i] = b[i] - lane_sum(t, k);
  }
  if (f.permuted)
    for (int k = n - 1; k >= 0; --k)
      if (f.transpositions[k] != k) std::swap(b[k], b[f.transpositions[k]]);
}


}  // namespace obs_track
