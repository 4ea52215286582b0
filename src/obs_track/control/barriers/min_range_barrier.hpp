#pragma once
// A safety barrier beside the observability ones: keep at least d_min from the target in 3D,
// h = ||p_r||^2 - d_min^2 >= 0 (squared so that it is smooth everywhere; p_r has z = 0 for a
// planar vehicle).
//
// Along the relative motion with the input held (vehicles/relative_motion.hpp),
//   h' = 2 p_r . v_r(u),   h'' = 2 ||v_r(u)||^2 + 2 p_r . a_r(u),
// enforced as an exponential CBF (Nguyen and Sreenath 2016) with a double pole at -lambda:
// h'' + 2 lambda h' + lambda^2 h >= 0 keeps h >= 0 whenever it holds with h' + lambda h >= 0 at
// the start. Where the inputs reach the motion through its acceleration only (the unicycle,
// the glider) h has relative degree 2 and the condition is drift + 2 p_r . a_r(u). An input
// that moves v_r directly (velocity_gain V != 0, e.g. an AUV's heave rate) enters h' too, and
// 2 ||v_r(u)||^2 makes the condition quadratic in it: the exact terms are
//   4 lambda p_r . V u + 4 v_r . V u + 2 u^T V^T V u
// (control/barriers/motion_condition.hpp, curvature 4 V^T V).
//
// Sampled data: that guarantee is for an input that changes continuously; held over a 0.2 s
// sample, an input that met the condition at the sample lets the tracker dip about 1 cm
// inside the boundary before the next (measured with state feedback, seed 1). The condition is
// therefore imposed on the buffered h_b = ||p_r||^2 - (d_min + buffer)^2, and the reported
// value is the unbuffered h (m^2): a buffer of a few cm makes h >= 0 hold at every sample.
//
// Output feedback: the filter sees the estimator's position, so the true distance can be
// smaller by the estimation error. `estimate_sigmas` k widens the buffer by
// k sqrt(lambda_max(P_pos)), the estimator's own standard deviation along its worst horizontal
// direction (taken as constant over the sample in the derivative: P changes slowly once the
// EKF has converged).

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier_params.hpp"

namespace obs_track {

// The distance a safety barrier's condition keeps: d_min + buffer, widened by k standard
// deviations of the estimator's position along its worst horizontal direction (shared by the
// minimum-range barriers).
double safety_reach(double distance, double buffer, double estimate_sigmas, const Eigen::MatrixXd& covariance);

class MinRangeBarrier final : public Barrier {
 public:
  MinRangeBarrier(double distance, double buffer, double rate, BarrierSoftness softness, double estimate_sigmas = 0.0)
      : Barrier(softness), distance_(distance), buffer_(buffer), rate_(rate), estimate_sigmas_(estimate_sigmas) {}
  const char* name() const override { return "min_range"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  RangeBound range_bound() const override { return RangeBound::lower; }
  double safety_distance() const override { return distance_; }

 private:
  double distance_;
  double buffer_;  // m, added to the distance in the condition only
  double rate_;    // lambda, 1/s
  double estimate_sigmas_;
};

}  // namespace obs_track
