#pragma once
// The settings of the target's Singer-model EKF (estimation.target_singer), declared once: a
// target whose acceleration is a first-order Gauss-Markov process (Singer, 1970), for a swimmer
// that manoeuvres now and then rather than drifting at a constant velocity.

#include <array>

#include "obs_track/estimation/target_guess_params.hpp"
#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct TargetSingerParams {
  // The meaning of its section, estimation.target_singer (scenario/scenario_keys.hpp).
  static constexpr const char* section_meaning = "the target's Singer-model EKF (estimation.estimator: target_singer)";
  TargetInitialGuess initial;
  std::array<double, 6> initial_variance{250.0, 150.0, 0.5, 0.5, 1e-4, 1e-4};  // over [q, v, a]
  double maneuver_time = 60.0;        // s, tau: the acceleration's correlation time
  double acceleration_std = 0.005;    // m/s^2, sigma_a: its stationary std
  double range_variance = 10.0;       // m^2, R the filter assumes
};

template <class Keys>
void declare_keys(Keys& keys, TargetSingerParams& p) {
  declare_keys(keys, p.initial);
  keys.reals("initial_variance", p.initial_variance,
             KeyRange::positive.at_most(1e12, "m^2: a thousand kilometres' std"), "m^2, m^2/s^2, m^2/s^4",
             "the diagonal of P(0) over [q_x, q_y, v_x, v_y, a_x, a_y]");
  keys.real("maneuver_time", p.maneuver_time, KeyRange::positive.at_most(1e6, "s: as long as any run"), "s",
            "tau: the correlation time of the target's acceleration (Singer's 1 / alpha)");
  keys.real("acceleration_std", p.acceleration_std, KeyRange::non_negative.at_most(100.0, "m/s^2: ten g"), "m/s^2",
            "sigma_a: the stationary std of the target's acceleration");
  keys.real("range_variance", p.range_variance, KeyRange::positive.at_most(1e8, "m^2: ten kilometres' std"), "m^2",
            "R, the range variance the filter assumes");
}

}  // namespace obs_track
