#pragma once
// The unicycle's EKF on [x_r, y_r, psi, v] with measurements [range, heading, speed], and its
// keys (ekf section of a unicycle scenario), declared once.

#include <array>

#include "obs_track/estimation/ekf_std_bound.hpp"

namespace obs_track {

struct EkfParams {
  std::array<double, 4> process_std{0.003, 0.003, 0.01, 0.005};  // Q per step = diag(std^2)
  std::array<double, 4> initial_std{0.5, 0.5, 0.05, 0.02};       // P0 = diag(std^2)
  std::array<double, 3> measurement_std{0.2, 0.02, 0.01};        // R = diag(std^2)
};

template <class Keys>
void declare_keys(Keys& keys, EkfParams& p) {
  keys.reals("process_std", p.process_std, KeyRange::non_negative.at_most(1e4, "a std beyond any state of a run"),
             "[m, m, rad, m/s]", "per step: Q = diag(std^2)");
  keys.reals("initial_std", p.initial_std, kEkfStdBound, "[m, m, rad, m/s]", "P0 = diag(std^2)");
  keys.reals("measurement_std", p.measurement_std, kEkfStdBound, "[m, rad, m/s]",
             "R = diag(std^2); if left out, [noise.range_std, noise.heading_std, noise.speed_std]");
}

}  // namespace obs_track
