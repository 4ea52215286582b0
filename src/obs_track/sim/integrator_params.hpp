#pragma once
// CVODE's settings for the plant over each sample interval (integrator section) and their
// keys, declared once. max_steps is a work limit (scenario_limits.hpp, a check after reading).

#include <array>
#include <climits>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

enum class IntegratorMethod { adams, bdf };
inline constexpr std::array kIntegratorMethods{IntegratorMethod::adams, IntegratorMethod::bdf};
const char* to_string(IntegratorMethod);

struct IntegratorParams {
  IntegratorMethod method = IntegratorMethod::adams;
  double rtol = 1e-9;
  double atol = 1e-11;
  long max_steps = 20000;  // per sample interval: caps the work so no scenario hangs a sweep
};

template <class Keys>
void declare_keys(Keys& keys, IntegratorParams& p) {
  keys.choice("method", p.method, kIntegratorMethods, "adams (non-stiff) or bdf (stiff)");
  keys.real("rtol", p.rtol,
            KeyRange::between(1e-14, 1.0,
                              "relative: CVODE cannot meet a relative tolerance near double precision and fails every "
                              "step; 1 is no accuracy at all"),
            "-", "relative tolerance");
  keys.real("atol", p.atol,
            KeyRange::positive.at_most(1.0, "an absolute error of 1 is as large as the states (metres, radians)"), "-",
            "absolute tolerance");
  keys.integer("max_steps", p.max_steps, 1L, LONG_MAX, "steps",
               "most internal steps per sample interval, so no scenario hangs a sweep");
}

}  // namespace obs_track
