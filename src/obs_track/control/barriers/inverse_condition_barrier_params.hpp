#pragma once
// The inverse_condition barrier's parameters (filter.barriers.inverse_condition), plain values: its class
// (inverse_condition_barrier.hpp) and the tests name them without its part (inverse_condition_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

struct InverseConditionBarrierParams {  // h = sigma_min / sigma_max of O_p - threshold
  bool enabled = false;
  double threshold = 0.1;          // in [0, 1)
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
