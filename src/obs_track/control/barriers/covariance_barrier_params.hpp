#pragma once
// The covariance barrier's parameters (filter.barriers.covariance), plain values: its class
// (covariance_barrier.hpp) and the tests name them without its part (covariance_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

struct CovarianceBarrierParams {   // h = trace_max - trace(P_pos), exponential CBF
  bool enabled = false;
  double trace_max = 0.02;         // m^2
  double rate = 0.5;               // lambda, 1/s: double pole of the exponential CBF
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
