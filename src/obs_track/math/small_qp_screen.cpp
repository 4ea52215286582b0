#include "obs_track/math/small_qp_screen.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace obs_track {

namespace {

// The enumeration's row tolerance (math/small_qp.cpp's kFeasibilityTolerance) and the margin
// the certificate asks for, relative to the same sizes (the header).
constexpr double kTau = 1e-10;
constexpr double kMargin = 1e-6;
constexpr double kNeverActiveMargin = 1e-3;
// Data beyond these magnitudes could overflow inside the enumeration (an infinite or NaN
// candidate passes its checks vacuously); the certificate then abstains.
constexpr double kLargest = 1e30;

// The widened interval of one variable (Z) and the bound R on |z_i| of accepted points.
struct Interval {
  bool lower = false, upper = false;
  double lo = 0.0, hi = 0.0;  // the tightest box rows: z_i >= lo, z_i <= hi
  double zlo = 0.0, zhi = 0.0, reach = 0.0;
};

// The functions below take the number of variables as N, or at run time (N = 0): the loops over
// them unroll for the sizes the filters build.
template <int N>
int variables(const SmallQpRows& p) {
  return N > 0 ? N : p.n;
}

// U + kMargin T for the weighted sum of rows (weights y on `rows`): negative certifies.
template <int N>
double certificate(const SmallQpRows& p, const std::array<Interval, kSmallQpMaxVariables>& box, const int* rows,
                   const double* y, int count) {
  const int n = variables<N>(p);
  double u = 0.0, t = 0.0;
  for (int r = 0; r < count; ++r) {
    const int j = rows[r];
    u -= y[r] * p.h[j];
    t += y[r] * (1.0 + std::abs(p.h[j]));
    for (int i = 0; i < n; ++i) t += y[r] * std::abs(p.G[j][i]) * box[static_cast<std::size_t>(i)].reach;
  }
  for (int i = 0; i < n; ++i) {
    double a = 0.0;
    for (int r = 0; r < count; ++r) a += y[r] * p.G[rows[r]][i];
    if (a == 0.0) continue;
    const Interval& b = box[static_cast<std::size_t>(i)];
    u += std::max(a * b.zlo, a * b.zhi);
  }
  return u + kMargin * t;
}

// The least value of row j over Z less kNeverActiveMargin of its size: positive when the row
// holds everywhere in Z by that margin.
template <int N>
double least_over_box(const SmallQpRows& p, const std::array<Interval, kSmallQpMaxVariables>& box, int j) {
  const int n = variables<N>(p);
  double least = -p.h[j], size = 1.0 + std::abs(p.h[j]);
  for (int i = 0; i < n; ++i) {
    const double g = p.G[j][i];
    if (g == 0.0) continue;
    const Interval& b = box[static_cast<std::size_t>(i)];
    least += std::min(g * b.zlo, g * b.zhi);
    size += std::abs(g) * b.reach;
  }
  return least - kNeverActiveMargin * size;
}

template <int N>
SmallQpScreen screen_with(const SmallQpRows& p);

}  // namespace

SmallQpScreen screen(const SmallQp& p) {
  const int n = static_cast<int>(p.G.cols()), m = static_cast<int>(p.G.rows());
  double G[kSmallQpMaxRows][kSmallQpMaxVariables];
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) G[j][i] = p.G(j, i);
  return screen(SmallQpRows{n, m, p.weights.data(), p.target.data(), G, p.h.data()});
}

SmallQpScreen screen(const SmallQpRows& p) {
  switch (p.n) {
    case 2: return screen_with<2>(p);
    case 3: return screen_with<3>(p);
    case 4: return screen_with<4>(p);
    case 5: return screen_with<5>(p);
    case 6: return screen_with<6>(p);
    default: return screen_with<0>(p);
  }
}

namespace {

template <int N>
SmallQpScreen screen_with(const SmallQpRows& p) {
  SmallQpScreen out;
  out.opposite.fill(-1);
  const int n = variables<N>(p), m = p.m;
  if (n == 0 || m == 0) return out;

  // One pass over the rows: finite and not too large (else no conclusion at all), which
  // variables each row involves, and which rows are box rows, the tightest of them per variable
  // and the last of each sign (the opposite rows below).
  std::array<Interval, kSmallQpMaxVariables> box{};
  std::array<unsigned, kSmallQpMaxRows> involves{};  // bit i: G[j][i] != 0
  std::array<int, kSmallQpMaxVariables> last_lower{}, last_upper{};  // the last +e_i and -e_i rows, or -1
  unsigned box_rows = 0;  // bit j: row j is a box row
  last_lower.fill(-1);
  last_upper.fill(-1);
  std::array<int, kSmallQpMaxRows> box_of{};  // (i + 1) sign for a box row of variable i, 0 for another
  for (int j = 0; j < m; ++j) {
    if (!(std::abs(p.h[j]) < kLargest)) return out;
    unsigned nz = 0;
    for (int i = 0; i < n; ++i) {
      const double g = p.G[j][i];
      if (!(std::abs(g) < kLargest)) return out;
      nz |= (g != 0.0 ? 1u : 0u) << i;
    }
    involves[static_cast<std::size_t>(j)] = nz;
    // A box row: a single non-zero, +-1.
    if (nz != 0 && (nz & (nz - 1)) == 0) {
      const int i = std::countr_zero(nz);
      const double g = p.G[j][i];
      if (g == 1.0 || g == -1.0) box_of[static_cast<std::size_t>(j)] = (i + 1) * (g > 0.0 ? 1 : -1);
    }
  }
  for (int i = 0; i < n; ++i)
    if (!(std::abs(p.target[i]) < kLargest && p.weights[i] > 1.0 / kLargest && p.weights[i] < kLargest)) return out;
  for (int j = 0; j < m; ++j) {
    const int code = box_of[static_cast<std::size_t>(j)];
    if (code == 0) continue;
    box_rows |= 1u << j;
    const int i = (code > 0 ? code : -code) - 1;
    Interval& b = box[static_cast<std::size_t>(i)];
    if (code > 0) {
      b.lo = b.lower ? std::max(b.lo, p.h[j]) : p.h[j];
      b.lower = true;
      last_lower[static_cast<std::size_t>(i)] = j;
    } else {
      b.hi = b.upper ? std::min(b.hi, -p.h[j]) : -p.h[j];
      b.upper = true;
      last_upper[static_cast<std::size_t>(i)] = j;
    }
  }

  // The variables the box rows bound, and their widened intervals Z: an accepted point has
  // z_i >= lo - tau (1 + |lo| + |z_i|) and z_i <= hi + tau (1 + |hi| + |z_i|), so
  // |z_i| <= R = (A (1 + tau) + tau) / (1 - tau) with A = max(|lo|, |hi|), and z_i lies in
  // [lo - tau (1 + A + R), hi + tau (1 + A + R)].
  int bounded = 0;
  unsigned bounded_mask = 0;
  std::array<int, kSmallQpMaxVariables> dims{};  // the bounded variables, in order
  for (int i = 0; i < n; ++i) {
    Interval& b = box[static_cast<std::size_t>(i)];
    if (!b.lower || !b.upper || !(b.lo <= b.hi)) continue;
    const double a = std::max(std::abs(b.lo), std::abs(b.hi));
    // Rounded up generously (2x): R and the widening only need to be upper bounds.
    b.reach = 2.0 * (a * (1.0 + kTau) + kTau) / (1.0 - kTau);
    const double widen = 2.0 * kTau * (1.0 + a + b.reach);
    b.zlo = b.lo - widen;
    b.zhi = b.hi + widen;
    bounded_mask |= 1u << i;
    dims[static_cast<std::size_t>(bounded++)] = i;
  }

  // The rows the certificate may weigh: not box rows, and only on bounded variables.
  std::array<int, kSmallQpMaxRows> rows{};
  int count = 0;
  for (int j = 0; j < m; ++j)
    if (!((box_rows >> j) & 1u) && (involves[static_cast<std::size_t>(j)] & ~bounded_mask) == 0)
      rows[static_cast<std::size_t>(count++)] = j;
  // The opposite box rows: +e_i and -e_i (the last row of the other sign).
  for (int j = 0; j < m; ++j) {
    const int code = box_of[static_cast<std::size_t>(j)];
    if (code != 0)
      out.opposite[static_cast<std::size_t>(j)] =
          code > 0 ? last_upper[static_cast<std::size_t>(code - 1)] : last_lower[static_cast<std::size_t>(-code - 1)];
  }
  // Soft rows out of reach of the box with their slack at 0 (the header): every passing set
  // holds them. The slack: the row's one unbounded column, at target 0, without box rows, and
  // zero in every other row.
  for (int j = 0; j < m; ++j) {
    if ((box_rows >> j) & 1u) continue;
    const unsigned unbounded = involves[static_cast<std::size_t>(j)] & ~bounded_mask;
    if (unbounded == 0 || (unbounded & (unbounded - 1)) != 0) continue;
    const int slack = std::countr_zero(unbounded);
    const Interval& b = box[static_cast<std::size_t>(slack)];
    if (!(p.target[slack] == 0.0 && !b.lower && !b.upper)) continue;
    bool own = true;  // no other row has this column
    for (int k = 0; k < m && own; ++k) own = k == j || !((involves[static_cast<std::size_t>(k)] >> slack) & 1u);
    if (!own) continue;
    // The certificate with the slack's column at 0: its interval is [0, 0] and its reach 0.
    const double one_weight = 1.0;
    if (certificate<N>(p, box, &j, &one_weight, 1) < 0.0) out.must_be_active[static_cast<std::size_t>(j)] = true;
  }
  if (count == 0) return out;

  // One row that cannot hold anywhere in Z; or one that holds everywhere in Z by a margin, and
  // so is never active if it has no slack (it involves only bounded variables, so it has none).
  const double one = 1.0;
  for (int r = 0; r < count; ++r) {
    const int j = rows[static_cast<std::size_t>(r)];
    if (certificate<N>(p, box, &j, &one, 1) < 0.0) {
      out.infeasible = true;
      return out;
    }
    if (least_over_box<N>(p, box, j) > 0.0) out.never_active[static_cast<std::size_t>(j)] = true;
  }
  if (count < 2 || bounded > 3) return out;

  // Two rows: y = (theta, 1 - theta) minimising max over Z's corners v of
  // theta A_v + (1 - theta) B_v (A, B the rows' residuals at v), a convex piecewise-linear
  // function of theta whose minimum is at 0, 1 or where two corners' lines cross.
  const int d = bounded;
  const int corners = 1 << d;
  // Each usable row's residual at each corner of Z (the pairs below share them).
  double at_corner[kSmallQpMaxRows][8];
  for (int r = 0; r < count; ++r) {
    const int j = rows[static_cast<std::size_t>(r)];
    for (int v = 0; v < corners; ++v) {
      double a = -p.h[j];
      for (int k = 0; k < d; ++k) {
        const Interval& iv = box[static_cast<std::size_t>(dims[static_cast<std::size_t>(k)])];
        const double z = (v >> k) & 1 ? iv.zhi : iv.zlo;
        a += p.G[j][dims[static_cast<std::size_t>(k)]] * z;
      }
      at_corner[r][v] = a;
    }
  }
  for (int r1 = 0; r1 < count; ++r1)
    for (int r2 = r1 + 1; r2 < count; ++r2) {
      const int j1 = rows[static_cast<std::size_t>(r1)], j2 = rows[static_cast<std::size_t>(r2)];
      const double* A = at_corner[r1];
      const double* B = at_corner[r2];
      // A corner where both rows hold makes every mix non-negative there, so the search below
      // could not find best < 0: skip it (the same verdict, at a fraction of the cost).
      bool both_hold = false;
      for (int v = 0; v < corners; ++v) both_hold = both_hold || (A[v] >= 0.0 && B[v] >= 0.0);
      if (both_hold) continue;
      auto worst = [&](double theta) {
        double w = -std::numeric_limits<double>::infinity();
        for (int v = 0; v < corners; ++v) w = std::max(w, theta * A[v] + (1.0 - theta) * B[v]);
        return w;
      };
      double best_theta = 0.0, best = worst(0.0);
      auto consider = [&](double theta) {
        if (!(theta > 0.0 && theta <= 1.0)) return;
        const double w = worst(theta);
        if (w < best) {
          best = w;
          best_theta = theta;
        }
      };
      consider(1.0);
      for (int v = 0; v < corners; ++v)
        for (int w = v + 1; w < corners; ++w) {
          const double slope = (A[v] - B[v]) - (A[w] - B[w]);
          if (slope != 0.0) consider((B[w] - B[v]) / slope);
        }
      if (!(best < 0.0)) continue;
      const int pair[2] = {j1, j2};
      const double y[2] = {best_theta, 1.0 - best_theta};
      if (certificate<N>(p, box, pair, y, 2) < 0.0) {
        out.infeasible = true;
        out.never_active.fill(false);
        return out;
      }
    }
  return out;
}

}  // namespace

bool certainly_infeasible(const SmallQp& p) { return screen(p).infeasible; }

}  // namespace obs_track
