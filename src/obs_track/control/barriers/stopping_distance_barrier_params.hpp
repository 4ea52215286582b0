#pragma once
// The stopping_distance barrier's parameters (filter.barriers.stopping_distance), plain values: its class
// (stopping_distance_barrier.hpp) and the tests name them without its part (stopping_distance_barrier_part.hpp:
// keys, flags, builder).

namespace obs_track {

// h = range - distance - v_c^2 / (2 a_b), first order, a_b the vehicle's braking deceleration
// (control/barriers/stopping_distance_barrier.hpp).
struct StoppingDistanceBarrierParams {
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double gain = 1.0;               // k_h, 1/s: h' + k_h h >= 0
  double braking_scale = 1.0;      // the fraction of the vehicle's braking deceleration budgeted, (0, 1]
  double speed_margin = 0.05;      // v_m, m/s: the closing speed budgeted is v_c + v_m
  bool soft = false;
  double penalty = 1e4;
};

}  // namespace obs_track
