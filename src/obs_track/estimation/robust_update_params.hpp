#pragma once
// The robust range update (estimation.gate_probability, estimation.huber_threshold), declared
// once: a chi-square gate on the range's innovation, and a Huber reweighting beyond a threshold
// (estimation/kalman.hpp, RangeUpdate). Both off by default (the paper's plain EKF).

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct RobustUpdateParams {
  double gate_probability = 0.0;  // 0: no gate
  double huber_threshold = 0.0;   // 0: no Huber weighting
};

template <class Keys>
void declare_keys(Keys& keys, RobustUpdateParams& p) {
  keys.real("gate_probability", p.gate_probability,
            KeyRange::non_negative.below(1.0, "1: a gate at probability 1 rejects nothing"), "1",
            "the chi-square(1) probability of the range's innovation gate: a range whose z^2 = nu^2 / S exceeds its "
            "quantile is rejected (0.9973: 3 sigma); 0: no gate");
  keys.real("huber_threshold", p.huber_threshold, KeyRange::non_negative.at_most(100.0, "sigmas"), "sigmas",
            "beyond |z| = huber_threshold the range's variance is scaled by |z| / huber_threshold (the Huber weight; "
            "1.345 is the usual); 0: none");
}

}  // namespace obs_track
