#pragma once
// The start every vehicle shares (horizontal relative position, heading, the estimate's offset)
// and the measurement noise's seed, with the unicycle's own start speed and noise beside them.
// Their keys are declared by the vehicles' parts (vehicles/*_part.hpp), which know which apply.

#include <array>
#include <cstdint>

namespace obs_track {

struct InitialConditions {
  std::array<double, 2> relative_position{3.0, 1.0};  // tracker minus target, m
  double heading = 0.0;                               // rad
  double speed = 0.0;                                 // m/s (unicycle)
  std::array<double, 2> estimate_offset{0.6, -0.8};   // initial estimate minus truth, m
};

struct NoiseParams {
  std::uint64_t seed = 1;
  double range_std = 0.2;     // m (unicycle)
  double heading_std = 0.02;  // rad (unicycle)
  double speed_std = 0.01;    // m/s (unicycle)
};

}  // namespace obs_track
