#include "obs_track/control/unicycle_one_step_mpc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "obs_track/math/gauss_legendre.hpp"

namespace obs_track {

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
// (tests/control/test_unicycle_one_step_mpc.cpp compares the two).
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

// Grids up to this size are searched coarse points first (below); larger ones point by point.
constexpr int kLargestSkippingGrid = 513;
constexpr int kCoarseStride = 4;

}  // namespace

OneStepChoice UnicycleOneStepMpc::solve(const Feedback& fb, const InputBox& box) const {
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
    std::array<double, kLargestSkippingGrid> root{};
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

  // Golden-section search on the bracket around the best grid point.
  double a = wlo + std::max(0, best - 1) * step;
  double b = wlo + std::min(n - 1, best + 1) * step;
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  OneStepChoice c1 = at(x1), c2 = at(x2);
  // The bracket cannot shrink below the spacing of doubles near it: a tolerance finer than
  // that (1e-300, say) would loop forever, so the search also stops at a few ulps, and after
  // the iterations that shrink any bracket of doubles to that (0.618^k below 2^-1074 / range).
  const double resolution = 8.0 * std::numeric_limits<double>::epsilon() * std::max({std::abs(a), std::abs(b), 1e-300});
  const double tolerance = std::max(params_.turn_rate_tolerance, resolution);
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
    if (c.cost < best_choice.cost) best_choice = c;
  return best_choice;
}

Eigen::VectorXd UnicycleOneStepMpc::command(const Feedback& fb, const InputBox& box) {
  return solve(fb, box).u;
}

}  // namespace obs_track
