#pragma once
// Builds the AUV's parts of a run from its scenario sections: the vehicle, its start, the noise
// of its four measurements, its EKF and its nominal tracker. The composition root
// (sim/build_parts.cpp) calls it and adds the target and the safety filter.

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/auv/auv_params.hpp"

namespace obs_track {

// `initial` gives the horizontal start (tracker minus target), heading, speed and the estimate's
// offset; `horizontal` the one-step MPC's turn-rate search; `target0` the target at t = 0.
void build_auv_parts(const AuvSpec& auv, const InitialConditions& initial, const OneStepMpcParams& horizontal,
                     double dt, const TargetState& target0, LoopParts& parts);

}  // namespace obs_track
