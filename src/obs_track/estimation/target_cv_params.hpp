#pragma once
// The settings of the target's constant-velocity EKF (estimation.target_cv), declared once.
// Their defaults are the target-localization setup's (docs/model/target-localization.md): its
// process covariance 1e-4 diag(10, 10, 1, 1) per 0.1 s step is 0.01, 0.01, 0.001, 0.001 per
// second here, so that the filter's rate of uncertainty does not change with simulation.dt.

#include <array>

#include "obs_track/estimation/target_guess_params.hpp"
#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct TargetCvParams {
  // The meaning of its section, estimation.target_cv (scenario/scenario_keys.hpp).
  static constexpr const char* section_meaning = "the target's constant-velocity EKF (estimation.estimator: target_cv)";
  TargetInitialGuess initial;
  std::array<double, 4> initial_variance{250.0, 150.0, 0.5, 0.5};
  std::array<double, 4> process_variance_rate{0.01, 0.01, 0.001, 0.001};
  double range_variance = 10.0;  // m^2, the variance the filter assumes (not the true noise)
};

template <class Keys>
void declare_keys(Keys& keys, TargetCvParams& p) {
  declare_keys(keys, p.initial);
  keys.reals("initial_variance", p.initial_variance,
             KeyRange::positive.at_most(1e12, "m^2: a thousand kilometres' std"), "m^2, m^2/s^2",
             "the diagonal of P(0) over [q_x, q_y, v_x, v_y]");
  keys.reals("process_variance_rate", p.process_variance_rate,
             KeyRange::non_negative.at_most(1e6, "per s: a random walk of kilometres a second"), "m^2/s, m^2/s^3",
             "the diagonal of Q per second over [q_x, q_y, v_x, v_y]; each step adds dt times it");
  keys.real("range_variance", p.range_variance, KeyRange::positive.at_most(1e8, "m^2: ten kilometres' std"), "m^2",
            "R, the range variance the filter assumes (the setup's 10, above the true noise on purpose)");
}

}  // namespace obs_track
