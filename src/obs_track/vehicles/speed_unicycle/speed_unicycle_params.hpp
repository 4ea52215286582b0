#pragma once
// The speed-commanded unicycle's parameters (vehicle, noise and ekf sections of its scenarios),
// each with its keys declared once. Defaults: the target-localization setup's tracker
// (docs/model/target-localization.md): 0 <= u <= 2 m/s, |r| <= 0.4 rad/s, range noise 0.5 m.

#include <array>

#include "obs_track/estimation/ekf_std_bound.hpp"
#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct SpeedUnicycleParams {
  double speed_min = 0.0;      // m/s (negative: reversing allowed)
  double speed_max = 2.0;      // m/s
  double turn_rate_max = 0.4;  // rad/s
};

template <class Keys>
void declare_keys(Keys& keys, SpeedUnicycleParams& p) {
  keys.real("speed_min", p.speed_min, KeyRange::within(100.0, "m/s: a hundred metres a second is no tracker"), "m/s",
            "lower bound on the commanded speed u (<= speed_max; negative allows reversing)");
  keys.real("speed_max", p.speed_max, KeyRange::positive.at_most(100.0, "m/s: a hundred metres a second is no tracker"),
            "m/s", "upper bound on the commanded speed u");
  keys.real("turn_rate_max", p.turn_rate_max,
            KeyRange::positive.at_most(100.0, "rad/s: three turns a sample at 5 Hz, beyond what a sampled controller steers"),
            "rad/s", "bound on |r| = |dpsi/dt|");
}

struct SpeedUnicycleNoiseParams {
  double range_std = 0.5;     // m
  double heading_std = 0.0;   // rad
};

template <class Keys>
void declare_keys(Keys& keys, SpeedUnicycleNoiseParams& p) {
  keys.real("range_std", p.range_std, KeyRange::non_negative.at_most(1e4, "m: noise beyond the run's distances"), "m",
            "std of the range");
  keys.real("heading_std", p.heading_std, KeyRange::non_negative.at_most(10.0, "rad: beyond it the noise wraps the circle"),
            "rad", "std of the heading psi");
}

// Its own EKF for estimation.unknown: tracker, on [x_r, y_r, psi] from [range, heading].
struct SpeedUnicycleEkfParams {
  std::array<double, 3> process_std{0.01, 0.01, 0.001};  // Q per step = diag(std^2)
  std::array<double, 3> initial_std{0.5, 0.5, 0.05};     // P0 = diag(std^2)
  std::array<double, 2> measurement_std{0.5, 0.01};      // R = diag(std^2)
};

template <class Keys>
void declare_keys(Keys& keys, SpeedUnicycleEkfParams& p) {
  keys.reals("process_std", p.process_std, KeyRange::non_negative.at_most(1e4, "a std beyond any state of a run"),
             "[m, m, rad]", "per step: Q = diag(std^2)");
  keys.reals("initial_std", p.initial_std, kEkfStdBound, "[m, m, rad]", "P0 = diag(std^2)");
  keys.reals("measurement_std", p.measurement_std, kEkfStdBound, "[m, rad]", "R = diag(std^2)");
}

struct SpeedUnicycleSpec {
  SpeedUnicycleParams vehicle;
  SpeedUnicycleNoiseParams noise;
  SpeedUnicycleEkfParams ekf;
};

}  // namespace obs_track
