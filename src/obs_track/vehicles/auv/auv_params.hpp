#pragma once
// The 3D kinematic AUV's parameters (docs/model/auv.md), each section's keys declared once in the
// targets' style: `declare_keys(keys, params)` names every key with its range, unit and meaning,
// for the reader, the writer of the resolved scenario and the reference alike. Plain values only
// (no Eigen, no scenario): scenario.hpp can hold an AuvSpec without a cycle.
//
// Where each section sits in a scenario file:
//   vehicle:                    AuvParams       (the input box and the speed bound)
//   initial:                    AuvStart        (depth; x_r, y_r, heading, speed are shared keys)
//   noise:                      AuvNoiseParams
//   ekf:                        AuvEkfParams
//   controller.one_step_mpc:    AuvDepthParams  (beside the shared turn-rate search keys)

#include <array>
#include <numbers>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// The bounds of a small survey AUV at low speed (docs/model/auv.md, "Bounds and why"). Surge
// acceleration and yaw rate are the unicycle's (0.3 m/s^2, pi/4 rad/s); the speed bound is
// higher than the unicycle's 0.3 m/s so that the AUV can outrun the paper's figure-8 target
// (about 0.23 m/s at its fastest) with margin; a heave rate of 0.3 m/s is what a small vehicle's
// vertical thrusters (or its dive planes at 0.5 m/s) give.
struct AuvParams {
  double speed_max = 0.5;                         // |v| <= speed_max, m/s, reversing allowed
  double turn_rate_max = std::numbers::pi / 4.0;  // |r| <= pi/4 rad/s
  double accel_max = 0.3;                         // |a| <= 0.3 m/s^2
  double heave_rate_max = 0.3;                    // |w| = |dz/dt| <= 0.3 m/s
  bool operator==(const AuvParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, AuvParams& p) {
  keys.real("speed_max", p.speed_max, KeyRange::positive, "m/s", "bound on the surge speed |v|; reversing is allowed");
  keys.real("turn_rate_max", p.turn_rate_max, KeyRange::positive, "rad/s", "bound on the yaw rate |r| = |dpsi/dt|");
  keys.real("accel_max", p.accel_max, KeyRange::positive, "m/s^2", "bound on the surge acceleration |a| = |dv/dt|");
  keys.real("heave_rate_max", p.heave_rate_max, KeyRange::positive, "m/s", "bound on the heave rate |w| = |dz/dt|");
}

// The AUV's start below the surface; the horizontal start, heading and speed are the shared
// `initial` keys (relative_position, heading, speed, estimate_offset).
struct AuvStart {
  double depth = 2.0;  // m, positive down
  bool operator==(const AuvStart&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, AuvStart& p) {
  keys.real("depth", p.depth, KeyRange::non_negative, "m", "the AUV's depth at t = 0, positive down");
}

// Measurement noise: an acoustic range (as the unicycle's), a pressure depth sensor, a compass
// and a speed log (a DVL's surge component).
struct AuvNoiseParams {
  double range_std = 0.2;     // m, the 3D range
  double depth_std = 0.02;    // m
  double heading_std = 0.02;  // rad
  double speed_std = 0.01;    // m/s
  bool operator==(const AuvNoiseParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, AuvNoiseParams& p) {
  keys.real("range_std", p.range_std, KeyRange::non_negative, "m", "std of the 3D range to the target");
  keys.real("depth_std", p.depth_std, KeyRange::non_negative, "m", "std of the AUV's depth");
  keys.real("heading_std", p.heading_std, KeyRange::non_negative, "rad", "std of the heading psi");
  keys.real("speed_std", p.speed_std, KeyRange::non_negative, "m/s", "std of the surge speed v");
}

// The EKF on [x_r, y_r, psi, v] (vehicles/auv/auv_ekf.hpp). Its measurement stds are those of
// [range, depth, heading, speed]; the depth's enters the range's variance through the depth
// difference the range is corrected for.
struct AuvEkfParams {
  std::array<double, 4> process_std{0.003, 0.003, 0.01, 0.005};   // per step, Q = diag(std^2)
  std::array<double, 4> initial_std{0.5, 0.5, 0.05, 0.02};        // P0 = diag(std^2)
  std::array<double, 4> measurement_std{0.2, 0.02, 0.02, 0.01};   // [range, depth, heading, speed]
  bool operator==(const AuvEkfParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, AuvEkfParams& p) {
  keys.reals("process_std", p.process_std, KeyRange::non_negative, "[m, m, rad, m/s]",
             "per step on [x_r, y_r, psi, v]: Q = diag(std^2)");
  keys.reals("initial_std", p.initial_std, KeyRange::positive, "[m, m, rad, m/s]", "P0 = diag(std^2)");
  keys.reals("measurement_std", p.measurement_std, KeyRange::positive, "[m, m, rad, m/s]",
             "of [range, depth, heading, speed]; if left out, the noise stds");
}

// The depth channel of the AUV's one-step MPC (vehicles/auv/auv_one_step_mpc.hpp): the depth
// reference is the target's depth plus `depth_offset` (positive: below the target), approached
// with the time constant `depth_time_constant`.
struct AuvDepthParams {
  double depth_offset = 1.0;          // m
  double depth_time_constant = 5.0;   // s
  bool operator==(const AuvDepthParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, AuvDepthParams& p) {
  keys.real("depth_offset", p.depth_offset, KeyRange::any, "m",
            "depth reference minus the target's depth (positive: below it); the reference is kept >= 0");
  keys.real("depth_time_constant", p.depth_time_constant, KeyRange::positive, "s",
            "time constant of the first-order approach to the depth reference the depth channel aims at");
}

// Everything the AUV adds to a scenario.
struct AuvSpec {
  AuvParams vehicle;
  AuvStart initial;
  AuvNoiseParams noise;
  AuvEkfParams ekf;
  AuvDepthParams depth;
  bool operator==(const AuvSpec&) const = default;
};

}  // namespace obs_track
