#pragma once
// A safety barrier that keeps the tracker within d_max of the target in 3D (an acoustic modem's
// reach, a tether): h = d_max^2 - ||p_r||^2 >= 0, min_range's barrier with the bound from above
// (min_range_barrier.hpp has the derivation).
//
// Along the relative motion with the input held (vehicles/relative_motion.hpp),
//   h' = -2 p_r . v_r(u),   h'' = -2 ||v_r(u)||^2 - 2 p_r . a_r(u),
// enforced as an exponential CBF with a double pole at -lambda:
// h'' + 2 lambda h' + lambda^2 h >= 0. Where an input moves v_r directly (the AUV's heave rate)
// -2 ||v_r(u)||^2 makes the condition concave in it, curvature -4 V^T V: its set of inputs is
// convex, unlike min_range's.
//
// Sampled data and output feedback as for min_range, with the bound from above: the condition
// is imposed on h_b = (d_max - buffer - k sigma)^2 - ||p_r||^2 (the reach shrinks by the
// buffer and by k standard deviations of the estimator's position, never below 0), and the
// reported value is the unbuffered h (m^2).

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/max_range_barrier_params.hpp"

namespace obs_track {

class MaxRangeBarrier final : public Barrier {
 public:
  MaxRangeBarrier(double distance, double buffer, double rate, BarrierSoftness softness, double estimate_sigmas = 0.0)
      : Barrier(softness), distance_(distance), buffer_(buffer), rate_(rate), estimate_sigmas_(estimate_sigmas) {}
  const char* name() const override { return "max_range"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  RangeBound range_bound() const override { return RangeBound::upper; }
  double safety_distance() const override { return distance_; }

 private:
  double distance_;
  double buffer_;  // m, taken off the distance in the condition only
  double rate_;    // lambda, 1/s
  double estimate_sigmas_;
};

}  // namespace obs_track
