#pragma once
// A safety barrier beside the observability ones: keep at least d_min from the target,
// h = ||p_r||^2 - d_min^2 >= 0 (squared so that it is smooth everywhere).
//
// For the unicycle h has relative degree 2 (the inputs act on speed and heading, the distance
// on position): h' = 2 p_r . v_r does not contain u, and
//   h'' = 2 ||v_r||^2 - 2 p_r . a_ta + 2 p_r . (cos psi, sin psi) u1 + 2 v p_r . (-sin psi, cos psi) u2.
// It is enforced as an exponential CBF (Nguyen and Sreenath 2016) with a double pole at
// -lambda: h'' + 2 lambda h' + lambda^2 h >= 0 keeps h >= 0 whenever it holds with
// h' + lambda h >= 0 at the start.
//
// Sampled data: that guarantee is for an input that changes continuously; held over a 0.2 s
// sample, an input that met the condition at the sample lets the tracker dip about 1 cm
// inside the boundary before the next (measured with state feedback, seed 1). The condition is
// therefore imposed on the buffered h_b = ||p_r||^2 - (d_min + buffer)^2, and the reported
// value is the unbuffered h (m^2): a buffer of a few cm makes h >= 0 hold at every sample.
//
// Output feedback: the filter sees the EKF's position, so the true distance can be smaller by
// the estimation error. `estimate_sigmas` k widens the buffer by k sqrt(lambda_max(P_pos)),
// the EKF's own standard deviation along its worst direction (taken as constant over the
// sample in the derivative: P changes slowly once the EKF has converged).

#include "obs_track/control/barrier.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

class UnicycleMinRangeBarrier final : public Barrier {
 public:
  UnicycleMinRangeBarrier(double distance, double buffer, double rate, BarrierSoftness softness,
                          double estimate_sigmas = 0.0)
      : Barrier(softness), distance_(distance), buffer_(buffer), rate_(rate), estimate_sigmas_(estimate_sigmas) {}
  const char* name() const override { return "min_range"; }
  BarrierCondition condition(const Feedback& feedback) const override;
  bool safety() const override { return true; }

 private:
  double distance_;
  double buffer_;  // m, added to the distance in the condition only
  double rate_;  // lambda, 1/s
  double estimate_sigmas_;
};

// The same barrier for the glider, on the 3D distance (the target swims at a constant depth):
// h = ||p_r||^2 + (z - z_ta)^2 - d_min^2, again relative degree 2 (the inputs act on the body
// acceleration), h'' = 2 ||v_r||^2 + 2 p_r . a_r(u) with the 3D relative acceleration of
// control/barriers/glider_relative_motion.hpp, linear in m0 and quadratic in delta. Buffer,
// rate and estimate_sigmas (on the EKF's horizontal covariance) as above.
class GliderMinRangeBarrier final : public Barrier {
 public:
  GliderMinRangeBarrier(const GliderParams& model, double distance, double buffer, double rate,
                        BarrierSoftness softness, double estimate_sigmas = 0.0)
      : Barrier(softness),
        model_(model),
        distance_(distance),
        buffer_(buffer),
        rate_(rate),
        estimate_sigmas_(estimate_sigmas) {}
  const char* name() const override { return "min_range"; }
  BarrierCondition condition(const Feedback& feedback) const override;
  bool safety() const override { return true; }

 private:
  GliderParams model_;
  double distance_;
  double buffer_;
  double rate_;
  double estimate_sigmas_;
};

}  // namespace obs_track
