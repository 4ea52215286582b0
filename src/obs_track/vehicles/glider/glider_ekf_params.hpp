#pragma once
// The glider's EKF on the horizontal relative position [x_r, y_r], with the range as
// measurement, and its keys (ekf section of a glider scenario), declared once.

#include "obs_track/estimation/ekf_std_bound.hpp"
#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct GliderEkfParams {
  double process_std = 0.003;  // per step, each axis, m
  double initial_std = 0.5;    // m
  double range_std = 0.2;      // R = range_std^2
};

template <class Keys>
void declare_keys(Keys& keys, GliderEkfParams& p) {
  keys.real("process_std", p.process_std, KeyRange::non_negative.at_most(1e4, "a std beyond any state of a run"),
            "m", "per step, each axis: Q = std^2 I");
  keys.real("initial_std", p.initial_std, kEkfStdBound, "m", "each axis: P0 = std^2 I");
  keys.real("range_std", p.range_std, kEkfStdBound, "m", "R = std^2; if left out, noise.range_std");
}

}  // namespace obs_track
