#pragma once
// The separation barrier's parameters (filter.barriers.separation), plain values: its class
// (separation_barrier.hpp) and the tests name them without its part (separation_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

struct SeparationBarrierParams {  // h = min_j ||p - p_j||^2 - distance^2, ahead with u held
  bool enabled = false;
  double distance = 10.0;          // m, the least distance kept to every other tracker
  double horizon = 2.0;            // s, how far ahead it is asked (at least the sample period)
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
