#pragma once
// The holonomic ROV's parameters (docs/model/rov.md), each section's keys declared once:
// `declare_keys(keys, params)` names every key with its range, unit and meaning, for the
// reader, the writer of the resolved scenario and the reference alike. Plain values only (no
// Eigen, no scenario): scenario.hpp can hold a RovSpec without a cycle.
//
// Where each section sits in a scenario file:
//   vehicle:                    RovParams       (the command box and the response time constants)
//   initial:                    RovStart        (depth; x_r, y_r, heading, surge speed are shared keys)
//   noise:                      RovNoiseParams
//   ekf:                        RovEkfParams
//   controller.one_step_mpc:    RovTrackParams  (the heading and depth channels beside the horizontal MPC)

#include <array>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// A BlueROV2-class vehicle under its velocity autopilot (docs/model/rov.md, "Bounds and why"):
// commanded surge, sway, heave speeds and yaw rate, each reached through a first-order response.
struct RovParams {
  double surge_max = 1.0;     // |u_cmd| <= 1 m/s
  double sway_max = 0.5;      // |v_cmd| <= 0.5 m/s
  double heave_max = 0.5;     // |w_cmd| <= 0.5 m/s
  double yaw_rate_max = 1.0;  // |r_cmd| <= 1 rad/s
  double surge_time_constant = 0.8;     // s
  double sway_time_constant = 0.8;      // s
  double heave_time_constant = 0.6;     // s
  double yaw_rate_time_constant = 0.5;  // s
  bool operator==(const RovParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, RovParams& p) {
  const KeyRange speed = KeyRange::positive.at_most(100.0, "m/s: far beyond any underwater vehicle");
  const KeyRange tau = KeyRange::between(1e-3, 1e3, "s: from a millisecond (an instant response) to a thousand seconds");
  keys.real("surge_max", p.surge_max, speed, "m/s", "bound on the commanded surge speed |u_cmd| (body x, forward)");
  keys.real("sway_max", p.sway_max, speed, "m/s", "bound on the commanded sway speed |v_cmd| (body y, to the left)");
  keys.real("heave_max", p.heave_max, speed, "m/s", "bound on the commanded heave speed |w_cmd| (down positive)");
  keys.real("yaw_rate_max", p.yaw_rate_max, KeyRange::positive.at_most(100.0, "rad/s: 16 turns a second"), "rad/s",
            "bound on the commanded yaw rate |r_cmd|");
  keys.real("surge_time_constant", p.surge_time_constant, tau, "s", "T_u of the surge response u' = (u_cmd - u) / T_u");
  keys.real("sway_time_constant", p.sway_time_constant, tau, "s", "T_v of the sway response v' = (v_cmd - v) / T_v");
  keys.real("heave_time_constant", p.heave_time_constant, tau, "s", "T_w of the heave response w' = (w_cmd - w) / T_w");
  keys.real("yaw_rate_time_constant", p.yaw_rate_time_constant, tau, "s",
            "T_r of the yaw-rate response r' = (r_cmd - r) / T_r");
}

// The ROV's start below the surface; the horizontal start, heading and surge speed are the
// shared `initial` keys (relative_position, heading, speed, estimate_offset). Sway, heave and
// yaw rate start at 0.
struct RovStart {
  double depth = 2.0;  // m, positive down
  bool operator==(const RovStart&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, RovStart& p) {
  keys.real("depth", p.depth, KeyRange::non_negative.at_most(1e4, "m: deeper than any ocean"), "m",
            "the ROV's depth at t = 0, positive down");
}

// Measurement noise: an acoustic range, a pressure depth sensor, a compass, a gyro and a
// Doppler velocity log (DVL) measuring the three body velocities.
struct RovNoiseParams {
  double range_std = 0.2;      // m, the 3D range
  double depth_std = 0.02;     // m
  double heading_std = 0.02;   // rad
  double yaw_rate_std = 0.01;  // rad/s
  double velocity_std = 0.01;  // m/s, each of the DVL's u, v, w
  bool operator==(const RovNoiseParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, RovNoiseParams& p) {
  keys.real("range_std", p.range_std, KeyRange::non_negative.at_most(1e4, "m: noise beyond the run's distances"), "m",
            "std of the 3D range to the target");
  keys.real("depth_std", p.depth_std, KeyRange::non_negative.at_most(1e4, "m: as range_std"), "m",
            "std of the ROV's depth");
  keys.real("heading_std", p.heading_std, KeyRange::non_negative.at_most(10.0, "rad: beyond it the noise wraps the circle"),
            "rad", "std of the heading psi");
  keys.real("yaw_rate_std", p.yaw_rate_std, KeyRange::non_negative.at_most(100.0, "rad/s: as vehicle.yaw_rate_max"),
            "rad/s", "std of the gyro's yaw rate r");
  keys.real("velocity_std", p.velocity_std, KeyRange::non_negative.at_most(100.0, "m/s: as vehicle.surge_max"), "m/s",
            "std of each of the DVL's body velocities u, v, w");
}

// The EKF on [x_r, y_r, u, v] (vehicles/rov/rov_ekf.hpp): the horizontal relative position and
// the horizontal body velocity. Its measurement stds are those of [range, depth, velocity]; the
// depth's enters the range's variance through the depth difference the range is corrected for.
// Which body velocity the controllers get under output feedback: the DVL's measurement, or
// the EKF's estimate (which filters the DVL's noise through the motion model).
enum class VelocityFeedback { measured, estimated };
inline constexpr std::array kVelocityFeedbacks{VelocityFeedback::measured, VelocityFeedback::estimated};
const char* to_string(VelocityFeedback);

struct RovEkfParams {
  std::array<double, 4> process_std{0.003, 0.003, 0.005, 0.005};  // per step, Q = diag(std^2)
  std::array<double, 4> initial_std{0.5, 0.5, 0.02, 0.02};        // P0 = diag(std^2)
  std::array<double, 3> measurement_std{0.2, 0.02, 0.01};         // [range, depth, velocity]
  VelocityFeedback velocity_feedback = VelocityFeedback::measured;
  bool operator==(const RovEkfParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, RovEkfParams& p) {
  keys.reals("process_std", p.process_std, KeyRange::non_negative.at_most(1e4, "as the noise stds"), "[m, m, m/s, m/s]",
             "per step on [x_r, y_r, u, v] (u, v the body velocity): Q = diag(std^2)");
  keys.reals("initial_std", p.initial_std, KeyRange::positive.at_most(1e4, "as the noise stds"), "[m, m, m/s, m/s]",
             "P0 = diag(std^2)");
  keys.reals("measurement_std", p.measurement_std, KeyRange::positive.at_most(1e4, "as the noise stds"), "[m, m, m/s]",
             "of [range, depth, velocity (each DVL axis)]; if left out, the noise stds");
  keys.choice("velocity_feedback", p.velocity_feedback, kVelocityFeedbacks,
              "the surge and sway the controllers get under output feedback: measured (the DVL's) or "
              "estimated (this EKF's); state feedback always gets the measured ones");
}

// The heading and depth channels of the ROV's tracker (vehicles/rov/rov_one_step_mpc.hpp): the
// heading is held at the start's (initial.heading), the depth reference is the target's depth
// plus `depth_offset`; each is approached along a first-order path with its time constant.
struct RovTrackParams {
  double depth_offset = 1.0;            // m
  double depth_time_constant = 5.0;     // s
  double heading_time_constant = 2.0;   // s
  bool operator==(const RovTrackParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, RovTrackParams& p) {
  keys.real("depth_offset", p.depth_offset, KeyRange::within(1e4, "m: as initial.depth"), "m",
            "depth reference minus the target's depth (positive: below it); the reference is kept >= 0");
  keys.real("depth_time_constant", p.depth_time_constant,
            KeyRange::between(1e-3, 1e6, "s: from a millisecond to a run of days"), "s",
            "time constant of the first-order approach to the depth reference the heave command aims at");
  keys.real("heading_time_constant", p.heading_time_constant,
            KeyRange::between(1e-3, 1e6, "s: from a millisecond to a run of days"), "s",
            "time constant of the first-order approach to the held heading (initial.heading) the yaw-rate command aims at");
}

// Everything the ROV adds to a scenario.
struct RovSpec {
  RovParams vehicle;
  RovStart initial;
  RovNoiseParams noise;
  RovEkfParams ekf;
  RovTrackParams track;
  bool operator==(const RovSpec&) const = default;
};

}  // namespace obs_track
