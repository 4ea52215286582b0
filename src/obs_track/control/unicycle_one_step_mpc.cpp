#include "obs_track/control/unicycle_one_step_mpc.hpp"

#include <algorithm>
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

OneStepChoice UnicycleOneStepMpc::solve(const Feedback& fb, const InputBox& box) const {
  const Eigen::Vector2d r0 = fb.state.head<2>();
  const double psi = fb.state[2], v = fb.state[3];
  const double lo = box.lower[0], hi = box.upper[0];
  auto at = [&](double w) {
    return best_acceleration(predict_one_step(r0, psi, v, w, dt_, fb.target.velocity), w, lo, hi);
  };

  const int n = std::max(3, params_.turn_rate_grid);
  const double wlo = box.lower[1], whi = box.upper[1];
  const double step = (whi - wlo) / (n - 1);
  int best = 0;
  OneStepChoice best_choice = at(wlo);
  for (int i = 1; i < n; ++i) {
    OneStepChoice c = at(wlo + i * step);
    if (c.cost < best_choice.cost) {
      best = i;
      best_choice = c;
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
