#pragma once
// The planar unicycle's kinematics, paper Eq. (18): state [x, y, psi, v], input [u1 =
// acceleration, u2 = turn rate], and its observability pieces (the barrier's Lie derivatives,
// Eq. 16, and the observability matrix, Eq. 19). Shared by every vehicle whose horizontal motion
// is a heading and a speed: the unicycle itself (vehicles/unicycle/) and the AUV's horizontal
// plane (vehicles/auv/).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "obs_track/math/gauss_legendre.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

template <class S>
using Vector4 = Eigen::Matrix<S, 4, 1>;

// Exact unicycle motion over h with (u1, u2) held and |v| saturating at vmax (the speed then
// stays at the bound for the rest of the step, as in the plant). Position is integrated by
// 4-point Gauss-Legendre, exact to rounding for |u2 h| <= 0.16 rad (see gauss_legendre.hpp).
// Templated so that the EKF can differentiate it with Eigen's AutoDiff.
template <class S>
Vector4<S> unicycle_step(const Vector4<S>& s, double u1, double u2, double h, double vmax) {
  using std::cos;
  using std::sin;
  const S psi0 = s[2];
  const S v0 = s[3];
  // Time at which the speed reaches its bound (h if it does not).
  S t_sat = S(h);
  if (u1 > 0.0) t_sat = (S(vmax) - v0) / u1;
  if (u1 < 0.0) t_sat = (S(-vmax) - v0) / u1;
  if (t_sat < S(0.0)) t_sat = S(0.0);
  if (t_sat > S(h)) t_sat = S(h);
  const S v_end = v0 + u1 * t_sat;

  auto ramp = [&](const S& t) -> Eigen::Matrix<S, 2, 1> {
    const S v = v0 + u1 * t, psi = psi0 + u2 * t;
    return Eigen::Matrix<S, 2, 1>(v * cos(psi), v * sin(psi));
  };
  auto cruise = [&](const S& t) -> Eigen::Matrix<S, 2, 1> {
    const S psi = psi0 + u2 * t;
    return Eigen::Matrix<S, 2, 1>(v_end * cos(psi), v_end * sin(psi));
  };
  Eigen::Matrix<S, 2, 1> dp = GaussLegendre4::integrate(S(0.0), t_sat, ramp);
  if (t_sat < S(h)) dp += GaussLegendre4::integrate(t_sat, S(h), cruise);

  Vector4<S> out;
  out << s[0] + dp[0], s[1] + dp[1], psi0 + u2 * h, v_end;
  return out;
}

// The unicycle over h with (u1, u2) held and no speed bound: for predictions whose inputs keep
// the speed in bounds by constraints (the observability MPC's speed rows). Templated on the
// scalar of both state and input, so that AutoDiff can differentiate it in the inputs.
template <class S>
Vector4<S> unicycle_free_step(const Vector4<S>& s, const S& u1, const S& u2, double h) {
  using std::cos;
  using std::sin;
  auto velocity = [&](const S& t) -> Eigen::Matrix<S, 2, 1> {
    const S v = s[3] + u1 * t, psi = s[2] + u2 * t;
    return Eigen::Matrix<S, 2, 1>(v * cos(psi), v * sin(psi));
  };
  const Eigen::Matrix<S, 2, 1> dp = GaussLegendre4::integrate(S(0.0), S(h), velocity);
  Vector4<S> out;
  out << s[0] + dp[0], s[1] + dp[1], s[2] + u2 * h, s[3] + u1 * h;
  return out;
}

// Lie-derivative pieces of the observability barrier B = D^2 (paper Eq. 16) for the
// unicycle: dB/dt = Lf B + Lg B u.
struct BarrierTerms {
  double D = 0.0;    // det(O_p) = x_r v_yr - y_r v_xr
  double B = 0.0;    // D^2
  double LfB = 0.0;  // drift part: -2 D (x_r a_yta - y_r a_xta)
  Eigen::Vector2d LgB = Eigen::Vector2d::Zero();
};

// At the controller-side state [x_r, y_r, psi, v] and the target's motion.
BarrierTerms unicycle_barrier(const Eigen::Vector4d& relative_state, const TargetState& target);

// Paper Eq. (19): gradients of h = [range^2 / 2, psi, v] and of their first Lie derivatives
// with respect to [x_r, y_r, psi, v].
Eigen::Matrix<double, 6, 4> unicycle_observability_matrix(const Eigen::Vector4d& relative_state,
                                                          const TargetState& target);

}  // namespace obs_track
