#pragma once
// Scores of the recorded run, computed after it (they change nothing in the run), and their
// keys (scores section), declared once. The empirical Gramian score (sim/empirical_gramian.hpp)
// sums over a sliding window of samples, perturbing the window's initial horizontal position by
// +-gramian_perturbation. The window's work is a limit (scenario_limits.hpp, a check after reading).

#include <climits>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct ScoreParams {
  int gramian_window = 10;             // samples (2 s at 5 Hz), >= 2
  double gramian_perturbation = 0.01;  // m, epsilon
  double settle_time = 200.0;          // s: the window of the after-convergence means starts here
};

template <class Keys>
void declare_keys(Keys& keys, ScoreParams& p) {
  keys.integer("gramian_window", p.gramian_window, 2, INT_MAX, "samples",
               "samples in the empirical Gramian's sliding window (10 = 2 s at 5 Hz); samples x min(window, samples) "
               "at most 2e8 unless --force: the score sums the window at every sample");
  keys.real("gramian_perturbation", p.gramian_perturbation,
            KeyRange::between(1e-9, 1e4,
                              "m: the central difference of ranges of metres needs a perturbation far above their "
                              "1e-16 m spacing, and one of 10 km is no derivative"),
            "m", "the +- perturbation of the window's initial horizontal position, epsilon");
  keys.real("settle_time", p.settle_time, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "the after-convergence window t >= settle_time of target_err_mean_m and pursuit_err_mean_m (the "
            "target-localization setup's 200 s)");
}

}  // namespace obs_track
