#include "obs_track/control/one_step_mpc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "obs_track/math/gauss_legendre.hpp"

namespace obs_track {

const char* to_string(TurnRateSearch search) {
  switch (search) {
    case TurnRateSearch::golden_section: return "golden_section";
    case TurnRateSearch::brent: return "brent";
  }
  return "?";
}

OneStepPrediction predict_one_step(const Eigen::Vector2d& r0, double psi, double v, double w,
                                   double dt, const Eigen::Vector2d& target_velocity) {
  // I0 = int_0^dt e(psi + w t) dt, I1 = int_0^dt t e(psi + w t) dt, e(a) = (cos a, sin a),
  // in one quadrature pass (the hot loop of the controller: one cos/sin pair per node).
  auto integrand = [&](double t) {
    const double c = std::cos(psi + w * t), s = std::sin(psi + w * t);
    return Eigen::Vector4d(c, s, t * c, t * s);
  };
  const Eigen::Vector4d I = GaussLegendre4::integrate(0.0, dt, integrand);
  const Eigen::Vector2d I0 = I.head<2>(), I1 = I.tail<2>();
  return {r0 + v * I0 - target_velocity * dt, I1};
}

OneStepChoice best_acceleration(const OneStepPrediction& p, double w, double lo, double hi) {
  const double dd = p.direction.squaredNorm();
  double u1 = dd > 0.0 ? -p.offset.dot(p.direction) / dd : 0.0;
  u1 = std::clamp(u1, lo, hi);
  return {Eigen::Vector2d(u1, w), (p.offset + u1 * p.direction).squaredNorm()};
}

namespace {

// The cost of one turn rate, at(w) == best_acceleration(predict_one_step(...), w, lo, hi) to the
// bit: the same operations in the same order (GaussLegendre4's nodes mapped to [0, dt], the
// weighted sum node by node, then the clamp), with what does not depend on w (the nodes, the
// target's step, the state) computed once per solve instead of once per evaluation
// (tests/control/test_one_step_mpc.cpp compares the two).
struct TurnRateCost {
  double r0x, r0y, psi, v, stepx, stepy, half, lo, hi;
  std::array<double, 4> t;

  TurnRateCost(const Eigen::Vector2d& r0, double psi_, double v_, double dt, const Eigen::Vector2d& target_velocity,
               double lo_, double hi_)
      : r0x(r0.x()), r0y(r0.y()), psi(psi_), v(v_), stepx(target_velocity.x() * dt), stepy(target_velocity.y() * dt),
        half((dt - 0.0) * 0.5), lo(lo_), hi(hi_) {
    const double mid = (dt + 0.0) * 0.5;
    for (std::size_t i = 0; i < 4; ++i) t[i] = mid + half * GaussLegendre4::nodes[i];
  }

  OneStepChoice at(double w) const {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const double c = std::cos(psi + w * t[i]), s = std::sin(psi + w * t[i]);
      const double wi = GaussLegendre4::weights[i];
      if (i == 0) {
        s0 = c * wi;
        s1 = s * wi;
        s2 = (t[i] * c) * wi;
        s3 = (t[i] * s) * wi;
      } else {
        s0 += c * wi;
        s1 += s * wi;
        s2 += (t[i] * c) * wi;
        s3 += (t[i] * s) * wi;
      }
    }
    const double ox = (r0x + v * (s0 * half)) - stepx, oy = (r0y + v * (s1 * half)) - stepy;
    const double dx = s2 * half, dy = s3 * half;
    const double dd = dx * dx + dy * dy;
    double u1 = dd > 0.0 ? -(ox * dx + oy * dy) / dd : 0.0;
    u1 = std::clamp(u1, lo, hi);
    const double px = ox + u1 * dx, py = oy + u1 * dy;
    return {Eigen::Vector2d(u1, w), px * px + py * py};
  }
};

constexpr double kInvPhi = 0.6180339887498949;  // (sqrt 5 - 1) / 2

// Golden-section search on [a, b]; the least of its last two points and the grid's best.
template <class Cost>
OneStepChoice refine_by_golden_section(const Cost& at, double a, double b, OneStepChoice best, double tolerance) {
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  OneStepChoice c1 = at(x1), c2 = at(x2);
  for (int iteration = 0; b - a > tolerance && iteration < 2000; ++iteration) {
    if (c1.cost <= c2.cost) {
      b = x2;
      x2 = x1;
      c2 = c1;
      x1 = b - kInvPhi * (b - a);
      c1 = at(x1);
    } else {
      a = x1;
      x1 = x2;
      c1 = c2;
      x2 = a + kInvPhi * (b - a);
      c2 = at(x2);
    }
  }
  for (const OneStepChoice& c : {c1, c2})
    if (c.cost < best.cost) best = c;
  return best;
}

// Brent's minimiser on [a, b] from the grid's best point x (cost known), to a bracket of
// width about tolerance. It keeps the three best points (x best, w second, v third); a step is
// the minimum of the parabola through them when that falls inside the bracket and moves less
// than half the step before last (so the steps shrink), else a golden-section step into the
// larger part of the bracket. Never closer than tol1 to a point already evaluated, where the
// rounding of the costs would decide. Returns the least cost evaluated, so never worse than
// the grid's best. Like the golden section it finds the bracket's one minimum (a cost that
// fell, rose and fell again within one grid step would be searched for one of its minima).
template <class Cost>
OneStepChoice refine_by_brent(const Cost& at, double a, double b, double x, OneStepChoice best, double tolerance) {
  constexpr double kGolden = 1.0 - kInvPhi;  // 0.382: the golden-section step's fraction
  const double tol1 = tolerance / 4.0, tol2 = 2.0 * tol1;
  double w = x, v = x, fx = best.cost, fw = fx, fv = fx;
  double d = 0.0, e = 0.0;  // the last step and the one before
  // Takes the cost at u into the bracket and the three best points.
  auto take = [&](double u, const OneStepChoice& cu) {
    if (cu.cost <= fx) {
      if (u < x) b = x; else a = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = cu.cost;
      if (cu.cost < best.cost) best = cu;
    } else {
      if (u < x) a = u; else b = u;
      if (cu.cost <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = cu.cost;
      } else if (cu.cost <= fv || v == x || v == w) {
        v = u;
        fv = cu.cost;
      }
    }
  };
  if ((x == a || x == b) && b - a > tol2) {
    // The grid's best at a bound of the turn rate (most steps of a tracking run, where the
    // turn saturates): one probe tol2 inside tells whether the cost rises into the box, and then
    // the bound is the bracket's minimum and nothing is left to refine.
    const double u = x == a ? x + tol2 : x - tol2;
    const OneStepChoice cu = at(u);
    if (cu.cost >= fx) return best;
    take(u, cu);
  }
  for (int iteration = 0; iteration < 2000; ++iteration) {
    const double m = 0.5 * (a + b);
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;  // bracket no wider than about 4 tol1
    bool parabolic = false;
    if (std::abs(e) > tol1) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      if (std::abs(p) < std::abs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol1 : -tol1;
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = (x < m ? b : a) - x;
      d = kGolden * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0.0 ? tol1 : -tol1);
    take(u, at(u));
  }
  return best;
}

// Grids up to this size are searched coarse points first (below); larger ones point by point.
constexpr int kLargestSkippingGrid = 513;
constexpr int kCoarseStride = 4;

}  // namespace

OneStepChoice OneStepMpc::solve(const Feedback& fb, const InputBox& box) const {
  const Eigen::Vector2d r0 = fb.state.head<2>();
  const double psi = fb.state[2], v = fb.state[3];
  const double lo = box.lower[0], hi = box.upper[0];
  const TurnRateCost cost(r0, psi, v, dt_, fb.target.velocity, lo, hi);
  auto at = [&](double w) { return cost.at(w); };

  const int n = std::max(3, params_.turn_rate_grid);
  const double wlo = box.lower[1], whi = box.upper[1];
  const double step = (whi - wlo) / (n - 1);
  int best = 0;
  OneStepChoice best_choice;
  if (n > kLargestSkippingGrid || !(step > 0.0) || !std::isfinite(step)) {
    best_choice = at(wlo);
    for (int i = 1; i < n; ++i) {
      OneStepChoice c = at(wlo + i * step);
      if (c.cost < best_choice.cost) {
        best = i;
        best_choice = c;
      }
    }
  } else {
    // The same grid point and choice as the loop above (the first point of least cost), with
    // fewer evaluations: every kCoarseStride-th point first, then the others only where the cost
    // could be below the best found. The root of the cost, |p(w)| at the best u1, changes with w
    // at most by L = |v| dt^2 / 2 + max|u1| dt^3 / 3: p = r0 + v I0(w) + u1 I1(w) - v_t dt, and
    // the quadrature's |dI0/dw| <= sum_i w_i t_i = dt^2 / 2, |dI1/dw| <= sum_i w_i t_i^2 = dt^3 / 3
    // (positive weights, exact on t and t^2). So a point at distance d from an evaluated one
    // with root r has a root of at least r - L d; where that exceeds the best root by more than
    // the rounding of the computed costs (delta, 1e-9 of the terms' size: about 10^5 times
    // their rounding), the point cannot be the least and is skipped.
    const double dt = dt_;
    const double L = (std::abs(v) * dt * dt / 2.0 + std::max(std::abs(lo), std::abs(hi)) * dt * dt * dt / 3.0) * (1.0 + 1e-9);
    const double terms = std::abs(r0.x()) + std::abs(r0.y()) + std::abs(v) * dt + std::abs(cost.stepx) +
                         std::abs(cost.stepy) + std::max(std::abs(lo), std::abs(hi)) * dt * dt;
    const double delta = 1e-9 * terms + 1e-300;
    // Left uninitialised: a point's root is read only at coarse points, all written first (zeroing
    // its 513 entries cost some 520 instructions a solve).
    std::array<double, kLargestSkippingGrid> root;
    auto consider = [&](int i) {
      const OneStepChoice c = at(wlo + i * step);
      root[static_cast<std::size_t>(i)] = std::sqrt(c.cost);
      if (i == 0 || c.cost < best_choice.cost || (c.cost == best_choice.cost && i < best)) {
        best = i;
        best_choice = c;
      }
    };
    for (int i = 0; i < n; i += kCoarseStride) consider(i);
    if ((n - 1) % kCoarseStride != 0) consider(n - 1);
    for (int i = 1; i < n - 1; ++i) {
      if (i % kCoarseStride == 0) continue;
      const int left = i - i % kCoarseStride, right = std::min(left + kCoarseStride, n - 1);
      const double bound = std::max(root[static_cast<std::size_t>(left)] - L * (i - left) * step,
                                    root[static_cast<std::size_t>(right)] - L * (right - i) * step) -
                           delta;
      if (bound > 0.0 && bound > std::sqrt(best_choice.cost) + delta) continue;
      consider(i);
    }
  }

  double a = wlo + std::max(0, best - 1) * step;
  double b = wlo + std::min(n - 1, best + 1) * step;
  // The bracket cannot shrink below the spacing of doubles near it: a tolerance finer than
  // that (1e-300, say) would loop forever, so the search also stops at a few ulps, and after
  // the iterations that shrink any bracket of doubles to that (0.618^k below 2^-1074 / range).
  const double resolution = 8.0 * std::numeric_limits<double>::epsilon() * std::max({std::abs(a), std::abs(b), 1e-300});
  const double tolerance = std::max(params_.turn_rate_tolerance, resolution);
  if (params_.turn_rate_search == TurnRateSearch::brent)
    return refine_by_brent(at, a, b, wlo + best * step, best_choice, tolerance);
  return refine_by_golden_section(at, a, b, best_choice, tolerance);
}

Eigen::VectorXd OneStepMpc::command(const Feedback& fb, const InputBox& box) {
  return solve(fb, box).u;
}

}  // namespace obs_track
