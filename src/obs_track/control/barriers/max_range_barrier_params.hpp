#pragma once
// The max_range barrier's parameters (filter.barriers.max_range), plain values: its class
// (max_range_barrier.hpp) and the tests name them without its part (max_range_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

// h = distance^2 - ||p_r||^2, exponential CBF. The default pole is slow (0.2 /s, min_range's is
// 1 /s): the barrier does not see the input limits, and with a fast pole the glider, which turns
// and changes depth slowly, is asked too late to turn back and leaves the bound (measured over 20
// seeds at the farthest its free run strays: 43 samples out at 1 /s on seed 2, none at 0.2 /s;
// the unicycle none at either). docs/model/barriers.md, "max_range".
struct MaxRangeBarrierParams {
  bool enabled = false;
  double distance = 10.0;          // m: an acoustic modem's reach, a tether's length
  double buffer = 0.03;            // m, taken off distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double rate = 0.2;               // lambda, 1/s: a slow pole (below)
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
