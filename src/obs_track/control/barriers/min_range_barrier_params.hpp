#pragma once
// The min_range barrier's parameters (filter.barriers.min_range), plain values: its class
// (min_range_barrier.hpp) and the tests name them without its part (min_range_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

struct MinRangeBarrierParams {     // h = ||p_r||^2 - distance^2, exponential CBF
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double rate = 1.0;               // lambda, 1/s
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
