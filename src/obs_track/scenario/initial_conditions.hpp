#pragma once
// The start every vehicle shares (horizontal relative position, heading, the estimate's offset)
// (and the start speed of the vehicles that have one), and the measurement noise's seed.
// Their keys are declared by the vehicles' parts (vehicles/*_part.hpp), which know which apply.

#include <array>
#include <cstdint>

namespace obs_track {

struct InitialConditions {
  std::array<double, 2> relative_position{3.0, 1.0};  // tracker minus target, m
  double heading = 0.0;                               // rad
  double speed = 0.0;                                 // m/s (unicycle, auv)
  std::array<double, 2> estimate_offset{0.6, -0.8};   // initial estimate minus truth, m
};

// The noise section's shared key: every random number of a run derives from the seed (the
// measurement stds are each vehicle's, in its Spec).
struct NoiseParams {
  std::uint64_t seed = 1;
};

}  // namespace obs_track
