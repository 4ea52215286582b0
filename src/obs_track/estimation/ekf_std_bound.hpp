#pragma once
// The bound on every EKF's standard-deviation keys (process, initial and measurement stds of
// each vehicle's ekf section).

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// A std of 1e4 (m, rad or m/s) is beyond any state of a run; its square, 1e8, keeps the
// covariance's products far from overflow.
inline constexpr KeyRange kEkfStdBound = KeyRange::positive.at_most(1e4, "a std beyond any state of a run");

}  // namespace obs_track
