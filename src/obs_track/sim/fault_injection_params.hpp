#pragma once
// Testing aids that make a run fail on purpose, to check that a failure is reported and loses
// nothing (scenario key `fault`, never written unless set). Not part of any model.

#include <optional>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

struct FaultInjection {
  // From this time on (s) the integrator's right-hand side returns NaN, as a broken model would.
  std::optional<double> nonfinite_derivative_at;
};

template <class Keys>
void declare_keys(Keys& keys, FaultInjection& p) {
  keys.optional_real("nonfinite_derivative_at", p.nonfinite_derivative_at,
                     KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
                     "testing aid: from this time on the plant's derivative is NaN, to produce a failing run on purpose "
                     "(never written unless set)");
}

}  // namespace obs_track
