#include "obs_track/math/small_qp.hpp"

#include "obs_track/math/small_ldlt.hpp"
#include "obs_track/math/small_qp_screen.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <bit>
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
// these sizes. Column-major GA x: each row's sum from 0, column by column, added to the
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
void solve_on_eigen(const SmallQp& p, const SmallQpVector& winv, const Subset& rows, Candidate& out) {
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

bool satisfies_kkt_eigen(const SmallQp& p, const Candidate& c) {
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

// ---------------------------------------------------------------------------------------------
// The same candidate and the same KKT verdict on plain arrays: solve_on_eigen and
// satisfies_kkt_eigen above, operation for operation (math/small_ldlt.hpp says which Eigen kernels
// do what), without Eigen's dynamic-size dispatch, which cost more than the arithmetic at these
// sizes, and with what every active set shares computed once per problem: each row scaled by
// W^{-1}, each row's product with the target, and the Gram matrix's entries as sets need them.
// Where the Eigen code would take another kernel (the Gram product at n + 2k >= 20 is a GEMM) or
// a value is not a finite number (where the two could differ in a NaN's fate), the set goes to
// the Eigen code itself.

constexpr int kMaxN = kSmallQpMaxVariables, kMaxM = kSmallQpMaxRows;

struct Workspace {
  int n = 0, m = 0;
  double winv[kMaxN];
  double c[kMaxN];
  double g[kMaxM][kMaxN];   // the rows
  double gw[kMaxM][kMaxN];  // g_j W^{-1}
  double h[kMaxM];
  double gc[kMaxM];         // g_j . c, as `times` sums it
  double gram[kMaxM][kMaxM];  // [r][s], r >= s: sum_l (g_r W^{-1})_l g_s,l, from its first term
  unsigned known[kMaxM] = {};  // bit s of known[r]: gram[r][s] computed
};

// The problem's values, copied as they are (the screen reads them too).
void copy(Workspace& w, const SmallQp& p) {
  w.n = static_cast<int>(p.target.size());
  w.m = static_cast<int>(p.G.rows());
  for (int l = 0; l < w.n; ++l) w.c[l] = p.target[l];
  for (int j = 0; j < w.m; ++j) {
    w.h[j] = p.h[j];
    for (int l = 0; l < w.n; ++l) w.g[j][l] = p.G(j, l);
  }
}

// What every set shares; false when a value is not a finite number: the problem then goes to the
// Eigen code whole.
bool load(Workspace& w, const SmallQpVector& winv) {
  for (int l = 0; l < w.n; ++l) {
    w.winv[l] = winv[l];
    if (!std::isfinite(w.winv[l]) || !std::isfinite(w.c[l])) return false;
  }
  for (int j = 0; j < w.m; ++j) {
    if (!std::isfinite(w.h[j])) return false;
    double s = 0.0;
    for (int l = 0; l < w.n; ++l) {
      const double gjl = w.g[j][l];
      if (!std::isfinite(gjl)) return false;
      w.gw[j][l] = gjl * w.winv[l];
      s = s + gjl * w.c[l];
    }
    w.gc[j] = s * 1.0 + 0.0;
  }
  return true;
}

template <int N>
double gram(Workspace& w, int r, int s) {
  if (!((w.known[r] >> s) & 1u)) {
    double v = w.gw[r][0] * w.g[s][0];
    for (int l = 1; l < N; ++l) v = v + w.gw[r][l] * w.g[s][l];
    w.gram[r][s] = v;
    w.known[r] |= 1u << s;
  }
  return w.gram[r][s];
}

// transpose_times with the result scaled into z: z_l = base_l + 0.5 (w_l^{-1} (G_A^T y)_l).
// (On the caller's local arrays: the compiler then knows that no store to z changes G.)
template <int K, int N>
void add_step(const double (&ga)[K][N], const double (&winv)[N], const double* y, const double* base, double* z) {
  for (int l = 0; l < N; ++l) {
    double even = 0.0, odd = 0.0;
    int j = 0;
    for (; j + 2 <= K; j += 2) {
      even = ga[j][l] * y[j] + even;
      odd = ga[j + 1][l] * y[j + 1] + odd;
    }
    double s = even + odd;
    for (; j < K; ++j) s += ga[j][l] * y[j];
    const double t = 1.0 * s + 0.0;
    z[l] = base[l] + 0.5 * (winv[l] * t);
  }
}

enum class Fast { rejected, candidate, eigen };

// solve_on_eigen's candidate into z and lam (lam[r] for the set's r-th row), K rows.
template <int K, int N>
Fast solve_on_fast(Workspace& w, const Subset& rows, double* z, double* lam) {
  constexpr int n = N;
  // (The enumeration's sets have at most n rows.)
  if constexpr (n + 2 * K >= 20 || K > N) return Fast::eigen;
  double ga[K][N], hA[K], winv[N];  // the set's rows of G and h, and W^{-1}
  int r[K];
  for (int a = 0; a < K; ++a) {
    r[a] = rows.rows[static_cast<std::size_t>(a)];
    for (int l = 0; l < n; ++l) ga[a][l] = w.g[r[a]][l];
    hA[a] = w.h[r[a]];
  }
  for (int l = 0; l < n; ++l) winv[l] = w.winv[l];
  SmallLdlt f;
  f.size = K;
  // The Gram matrix's lower triangle as Eigen's lazy product writes it: column by column, pairs
  // of rows as packets summed from 0 (which adds +0 to the coefficient's own sum), the rows
  // before and after them as coefficients (Core/AssignEvaluator.h, SliceVectorizedTraversal).
  constexpr int step = K % 2;
  int start = 0;
  double largest = 0.0;
  for (int b = 0; b < K; ++b) {
    const int end = start + ((K - start) & ~1);
    for (int a = b; a < K; ++a) {
      double v = gram<N>(w, r[a], r[b]);
      if (start <= a && a < end) v = 0.0 + v;
      if (!std::isfinite(v)) return Fast::eigen;
      f.a[a][b] = v;
    }
    const double d = std::abs(f.a[b][b]);
    largest = b == 0 ? d : std::max(largest, d);
    start = std::min((start + step) % 2, K);
  }
  const double scale = std::max(1.0, largest);
  switch (factorise<K>(f, 1e-12 * scale)) {
    case LdltOutcome::not_finite: return Fast::eigen;
    case LdltOutcome::small_pivot: return Fast::rejected;
    case LdltOutcome::factorised: break;
  }
  double zs[N], ls[K], dlam[K];
  for (int a = 0; a < K; ++a) ls[a] = 2.0 * (hA[a] - w.gc[r[a]]);
  solve_in_place<K>(f, ls);
  add_step<K, N>(ga, winv, ls, w.c, zs);
  for (int pass = 0; pass < 2; ++pass) {
    for (int a = 0; a < K; ++a) {
      double s = 0.0;
      for (int l = 0; l < n; ++l) s += ga[a][l] * zs[l];
      dlam[a] = 2.0 * (hA[a] - (s * 1.0 + 0.0));
    }
    solve_in_place<K>(f, dlam);
    add_step<K, N>(ga, winv, dlam, zs, zs);
    for (int a = 0; a < K; ++a) ls[a] += dlam[a];
  }
  for (int l = 0; l < n; ++l)
    if (!std::isfinite(zs[l])) return Fast::eigen;
  for (int a = 0; a < K; ++a)
    if (!std::isfinite(ls[a])) return Fast::eigen;
  for (int l = 0; l < n; ++l) z[l] = zs[l];
  for (int a = 0; a < K; ++a) lam[a] = ls[a];
  return Fast::candidate;
}

// satisfies_kkt_eigen on a finite candidate, N variables.
template <int N>
bool satisfies_kkt_fast(const Workspace& w, const Subset& rows, const double* z, const double* lam) {
  double largest = 0.0;
  for (int a = 0; a < rows.size; ++a) largest = std::max(largest, std::abs(lam[a]));
  const double lambda_scale = std::max(1.0, largest);
  for (int a = 0; a < rows.size; ++a)
    if (lam[a] < -kMultiplierTolerance * lambda_scale) return false;
  for (int j = 0; j < w.m; ++j) {
    double dot = w.g[j][0] * z[0];
    for (int l = 1; l < N; ++l) dot = dot + w.g[j][l] * z[l];
    const double residual = dot - w.h[j];
    if (residual >= 0.0) continue;
    double size = std::abs(w.g[j][0]) * std::abs(z[0]);
    for (int l = 1; l < N; ++l) size = size + std::abs(w.g[j][l]) * std::abs(z[l]);
    if (residual < -kFeasibilityTolerance * (1.0 + std::abs(w.h[j]) + size)) return false;
  }
  return true;
}

// Binomial coefficients C(a, b) for a, b <= kMaxM.
struct Binomials {
  int c[kMaxM + 1][kMaxM + 1] = {};
  constexpr Binomials() {
    for (int a = 0; a <= kMaxM; ++a) {
      c[a][0] = 1;
      for (int b = 1; b <= a; ++b) c[a][b] = c[a - 1][b - 1] + (b <= a - 1 ? c[a - 1][b] : 0);
    }
  }
};
constexpr Binomials kBinomials{};

// The enumeration visits the sets of each size k in lexicographic order of their sorted rows,
// after every smaller set, counting each (SmallQpSolution::active_sets_tried is the position of
// the set that passes, from 1). This is that position of `rows` (k of them, sorted) among m rows.
int position(const Subset& rows, int m) {
  int before = 0;
  for (int k = 0; k < rows.size; ++k) before += kBinomials.c[m][k];
  const int k = rows.size;
  int previous = -1;
  for (int a = 0; a < k; ++a) {
    const int row = rows.rows[static_cast<std::size_t>(a)];
    for (int x = previous + 1; x < row; ++x) before += kBinomials.c[m - 1 - x][k - 1 - a];
    previous = row;
  }
  return before + 1;
}

// The sets that can pass, in the enumeration's order: the screen (math/small_qp_screen.hpp) says
// which cannot: those holding a never-active row, or both bounds of one variable, or lacking a
// row that must be active. The others are the sets that hold every row of `must` and k - |must|
// of the rows `free` (neither never-active nor in must), and among those the enumeration's
// (lexicographic) order is the order of the free part alone: of two such sets the one holding
// the smallest row they do not share comes first, and that row is a free one. Calls visit(rows)
// for each such set of size k, rows sorted, until it returns true.
struct SetRule {
  int free[kMaxM];  // the rows a set may hold besides `must`, sorted
  int free_count = 0;
  unsigned must = 0;  // rows every set holds
  int must_count = 0;
  unsigned next_excluded = 0;  // bit q: free[q] and free[q + 1] are opposite box rows
  unsigned pairs[kMaxM];       // the other opposite pairs, as row masks
  int pair_count = 0;
};

template <class Visit>
bool for_each_set(const SetRule& rule, int k, Visit visit) {
  const int t = k - rule.must_count, count = rule.free_count;
  if (t < 0 || t > count) return false;
  int pick[kMaxN];
  for (int i = 0; i < t; ++i) pick[i] = i;
  Subset s;
  s.size = k;
  while (true) {
    unsigned held = rule.must, picked = 0;  // picked: bit q for free[q]
    for (int i = 0; i < t; ++i) {
      held |= 1u << rule.free[pick[i]];
      picked |= 1u << pick[i];
    }
    bool opposite = ((picked & rule.next_excluded) << 1) & picked;
    for (int q = 0; q < rule.pair_count; ++q) opposite = opposite || (held & rule.pairs[q]) == rule.pairs[q];
    if (!opposite) {
      int r = 0;
      for (unsigned bits = held; bits != 0; bits &= bits - 1) s.rows[static_cast<std::size_t>(r++)] = std::countr_zero(bits);
      if (visit(s)) return true;
    }
    int i = t - 1;
    while (i >= 0 && pick[i] == count - t + i) --i;
    if (i < 0) return false;
    ++pick[i];
    for (int j = i + 1; j < t; ++j) pick[j] = pick[j - 1] + 1;
  }
}

// The enumeration with N variables (N = 0: on the Eigen code only): the first set whose
// candidate passes the KKT check, into out; false when none does.
template <int N>
bool enumerate(const SmallQp& p, const SmallQpVector& winv, Workspace& w, const SetRule& rule, SmallQpSolution& out) {
  const int m = w.m, n = w.n;
  Candidate c;
  double z[kMaxN] = {}, lam[kMaxN] = {};
  for (int k = 0; k <= std::min(m, n); ++k) {
    const bool found = for_each_set(rule, k, [&](const Subset& rows) {
      Fast f = Fast::eigen;
      if constexpr (N > 0) {
        switch (rows.size) {
          case 0:
            for (int l = 0; l < N; ++l) z[l] = w.c[l];
            f = Fast::candidate;
            break;
          case 1: f = solve_on_fast<1, N>(w, rows, z, lam); break;
          case 2: f = solve_on_fast<2, N>(w, rows, z, lam); break;
          case 3: f = solve_on_fast<3, N>(w, rows, z, lam); break;
          case 4: f = solve_on_fast<4, N>(w, rows, z, lam); break;
          case 5: f = solve_on_fast<5, N>(w, rows, z, lam); break;
          case 6: f = solve_on_fast<6, N>(w, rows, z, lam); break;
          case 7: f = solve_on_fast<7, N>(w, rows, z, lam); break;
          case 8: f = solve_on_fast<8, N>(w, rows, z, lam); break;
          default: break;
        }
      }
      if (f == Fast::rejected) return false;
      if constexpr (N > 0) {
        if (f == Fast::candidate) {
          if (!satisfies_kkt_fast<N>(w, rows, z, lam)) return false;
          out.feasible = true;
          out.z.resize(n);
          for (int l = 0; l < n; ++l) out.z[l] = z[l];
          out.multipliers.setZero(m);
          for (int r = 0; r < rows.size; ++r) out.multipliers[rows.rows[static_cast<std::size_t>(r)]] = lam[r];
        }
      }
      if (f == Fast::eigen) {
        solve_on_eigen(p, winv, rows, c);
        if (!c.ok || !satisfies_kkt_eigen(p, c)) return false;
        out.feasible = true;
        out.z = c.z;
        out.multipliers = c.lambda;
      }
      out.active.fill(false);
      for (int r = 0; r < rows.size; ++r) out.active[static_cast<std::size_t>(rows.rows[static_cast<std::size_t>(r)])] = true;
      out.active_sets_tried = position(rows, m);
      return true;
    });
    if (found) return true;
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
  const int largest_set = std::min(m, n);
  int all_sets = 0;
  for (int k = 0; k <= largest_set; ++k) all_sets += kBinomials.c[m][k];
  Workspace w;
  copy(w, p);
  // What the screen decides before the enumeration (math/small_qp_screen.hpp): an infeasible
  // problem has no passing active set, so the enumeration below would try them all (its count
  // is reported all the same) and end as this does; and sets that cannot pass are skipped.
  const SmallQpScreen sieve = screen(SmallQpRows{n, m, p.weights.data(), w.c, w.g, w.h});
  if (sieve.infeasible) {
    out.active_sets_tried = all_sets;
    out.z = p.target;
    out.multipliers = SmallQpRowVector::Zero(m);
    out.active.fill(false);
    return out;
  }
  SetRule rule;
  int free_position[kMaxM];
  for (int j = 0; j < m; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    free_position[j] = -1;
    if (sieve.must_be_active[jj]) {
      rule.must |= 1u << j;
      ++rule.must_count;
    } else if (!sieve.never_active[jj]) {
      free_position[j] = rule.free_count;
      rule.free[rule.free_count++] = j;
    }
  }
  for (int j = 0; j < m; ++j) {
    const int o = sieve.opposite[static_cast<std::size_t>(j)];
    if (o < 0) continue;
    if (free_position[j] >= 0 && free_position[o] == free_position[j] + 1)
      rule.next_excluded |= 1u << free_position[j];
    else if (!(free_position[o] >= 0 && free_position[j] == free_position[o] + 1))
      rule.pairs[rule.pair_count++] = (1u << j) | (1u << o);
  }
  const SmallQpVector winv = p.weights.cwiseInverse();
  const bool fast = load(w, winv);
  bool found = false;
  switch (fast ? n : 0) {
    case 1: found = enumerate<1>(p, winv, w, rule, out); break;
    case 2: found = enumerate<2>(p, winv, w, rule, out); break;
    case 3: found = enumerate<3>(p, winv, w, rule, out); break;
    case 4: found = enumerate<4>(p, winv, w, rule, out); break;
    case 5: found = enumerate<5>(p, winv, w, rule, out); break;
    case 6: found = enumerate<6>(p, winv, w, rule, out); break;
    case 7: found = enumerate<7>(p, winv, w, rule, out); break;
    case 8: found = enumerate<8>(p, winv, w, rule, out); break;
    default: found = enumerate<0>(p, winv, w, rule, out); break;
  }
  if (found) return out;
  out.active_sets_tried = all_sets;
  out.z = p.target;
  out.multipliers = SmallQpRowVector::Zero(m);
  out.active.fill(false);
  return out;
}

}  // namespace obs_track
