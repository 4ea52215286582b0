#pragma once
// A minimum range that sees the vehicle's braking limit: keep the range above d_min
// plus the distance the vehicle needs to shed its closing speed,
//
//   h = |p_r| - d_min - max(0, v_c + v_m)^2 / (2 a_b),   v_c = -p_r . v_r / |p_r|,
//
// with a_b the vehicle's deceleration capability along the line of sight
// (Vehicle::braking_deceleration; docs/model/barriers.md, "Stopping distance"), times
// braking_scale. max(0, .)^2 is C1, so h is C1 everywhere. h >= 0 says the vehicle can still
// stop short of d_min by braking at a_b, with the margin speed v_m to spare. Why v_m > 0: with
// v_m = 0 the input reaches h only while closing (weight max(0, v_c) / a_b); at v_c <= 0, h is
// the plain range, of relative degree 2, and a sample that ended inside the buffer cannot be
// corrected by the first-order condition (measured: the unicycle's steps given up sat there,
// tangential at v_c ~ 0). With v_m > 0 the input acts down to v_c = -v_m. The filter enforces the first-order
// condition h' + k h >= 0 (gain k), which reaches the input through the relative acceleration
// (the closing speed's rate) and, for a vehicle that commands a velocity directly (the AUV's
// heave rate), through the relative velocity.
//
// Writing n = p_r / r, v0 = v_r(0) (the part of the relative velocity no held input moves) and
// s = max(0, v_c + v_m), with a_b taken constant over the sample:
//   v_c' = -(v0 . v_r(u)) / r - n . a_r(u) - v_c (n . v_r(u)) / r,
//   h'   = n . v_r(u) - (s / a_b) v_c',
// i.e. acceleration weight (s / a_b) n and velocity weight n + s / (a_b r) (v0 + v_c n) in
// motion_condition's form.
//
// As min_range: the condition keeps d_min + buffer (+ k sigma of the EKF's position, output
// feedback); the reported value is the unbuffered h, in metres.

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier_params.hpp"

namespace obs_track {

class StoppingDistanceBarrier final : public Barrier {
 public:
  StoppingDistanceBarrier(double distance, double buffer, double gain, BarrierSoftness softness,
                          double estimate_sigmas = 0.0, double braking_scale = 1.0, double speed_margin = 0.0)
      : Barrier(softness),
        distance_(distance),
        buffer_(buffer),
        gain_(gain),
        estimate_sigmas_(estimate_sigmas),
        braking_scale_(braking_scale),
        speed_margin_(speed_margin) {}
  const char* name() const override { return "stopping_distance"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  RangeBound range_bound() const override { return RangeBound::lower; }
  double safety_distance() const override { return distance_; }

 private:
  double distance_;
  double buffer_;  // m, added to the distance in the condition only
  double gain_;    // k, 1/s
  double estimate_sigmas_;
  double braking_scale_;  // the fraction of a_b budgeted
  double speed_margin_;   // v_m, m/s
};

}  // namespace obs_track
