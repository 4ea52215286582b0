#pragma once
// The bearing_rate barrier's parameters (filter.barriers.bearing_rate), plain values: its class
// (bearing_rate_barrier.hpp) and the tests name them without its part (bearing_rate_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

struct BearingRateBarrierParams {  // h = |p_r x v_r| - rate ||p_r||^2 at the next sample
  bool enabled = false;
  double rate = 0.02;              // rad/s, the least line-of-sight rate kept
  double horizon = 3.0;            // s, how far ahead it is asked (at least the sample period)
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
