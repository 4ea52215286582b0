#pragma once
// The pursuit law's settings (controller.pursuit_circle), declared once. Defaults are the
// target-localization setup's one-tracker case (docs/model/target-localization.md).

#include <array>
#include <numbers>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct PursuitCircleParams {
  double radius = 30.0;                         // m, of the circle about the (estimated) target
  double phase = 0.0;                           // rad, phi: the tracker's place on the circle
  double angular_rate = 0.05;                   // rad/s, omega: the desired gamma'
  double offset = -1.0;                         // m, delta: epsilon = (delta, 0), the body-frame point that tracks
  std::array<double, 2> gains{0.4, 0.2};        // 1/s, K = diag(k1, k2)
  double path_gain = 500.0;                     // 1/s, k_z of gamma''
  double initial_parameter = -std::numbers::pi / 4.0;  // rad, gamma(0)
  std::array<double, 2> parameter_acceleration_bounds{-0.001, 0.01};  // rad/s^2, the clamp of gamma''
};

template <class Keys>
void declare_keys(Keys& keys, PursuitCircleParams& p) {
  keys.real("radius", p.radius, KeyRange::positive.at_most(1e5, "m: a hundred kilometres"), "m",
            "radius of the circle about the estimated target");
  keys.real("phase", p.phase, KeyRange::within(1e3, "rad: 160 turns"), "rad", "phi: r(gamma) = radius (cos, sin)(gamma + phi)");
  keys.real("angular_rate", p.angular_rate, KeyRange::within(10.0, "rad/s: beyond any vehicle's turn"), "rad/s",
            "omega, the desired rate of the path parameter gamma");
  keys.real("offset", p.offset,
            KeyRange::within(1e3, "m: a point a kilometre off the vehicle"),
            "m", "delta: the tracked point epsilon = (delta, 0) in the body frame (nonzero: Delta = diag(1, -delta))");
  keys.reals("gains", p.gains, KeyRange::positive.at_most(1e3, "1/s: far beyond the sample rate"), "1/s",
             "K = diag(k1, k2) on the body-frame error");
  keys.real("path_gain", p.path_gain, KeyRange::non_negative.at_most(1e6, "1/s"), "1/s",
            "k_z: gamma'' = -k_z (gamma' - omega) + e^T R(psi)^T dr/dgamma, then clamped");
  keys.real("initial_parameter", p.initial_parameter, KeyRange::within(1e3, "rad: 160 turns"), "rad", "gamma(0)");
  keys.reals("parameter_acceleration_bounds", p.parameter_acceleration_bounds,
             KeyRange::within(100.0, "rad/s^2: beyond any vehicle's turn"), "rad/s^2",
             "[lower, upper] clamp of gamma'' (lower <= upper)");
}

}  // namespace obs_track
