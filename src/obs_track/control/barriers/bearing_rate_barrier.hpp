#pragma once
// The bearing-rate barrier (docs/model/barriers.md, "Bearing rate"): observability of a target
// whose velocity is unknown, from the range alone. A range informs only along the line of sight;
// the target's position across it, and its velocity, become known only as the line of sight
// turns. Its rate is theta' = (p_r x v_r) / ||p_r||^2 (p_r, v_r the horizontal relative position
// and velocity, x the planar cross product): the paper's det O_p = p_r x v_r over the squared
// range, the same quantity made scale-free in the range. The barrier keeps it away from zero in
// the sense the vehicle already turns (sigma = +-1, the sign at the nominal input):
//
//   h = sigma (p_r x v_r) - rate ||p_r||^2 >= 0.
//
// Relative degree: for a vehicle commanded in velocity h depends on the input at once (degree
// 0: an input constraint), for one commanded in acceleration through a_r (degree 1). The
// condition is taken a horizon T ahead (at least a sample) with the input held, from the relative
// motion's second-order expansion, p_r1 = p_r + v_r(u) T + a_r(u) T^2 / 2, v_r1 = v_r(u) + a_r(u) T:
// h(p_r1, v_r1) >= 0, in which both a speed and a turn rate act (a turn needs T long enough to
// show: at one 0.1 s sample its effect is a hundredth of the speed's). It is a polynomial in u, given to
// the filter linearised about the nominal input and checked exactly there (Barrier::linearised).

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/bearing_rate_barrier_params.hpp"

namespace obs_track {

class BearingRateBarrier final : public Barrier {
 public:
  BearingRateBarrier(double rate, double dt, BarrierSoftness softness) : Barrier(softness), rate_(rate), dt_(dt) {}
  const char* name() const override { return "bearing_rate"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  bool linearised() const override { return true; }
  ExactCheck exact(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  BarrierCondition condition_about(const BarrierContext& context, const Eigen::VectorXd& u) const override;

 private:
  // h one sample ahead with u held, in the sense sigma.
  double ahead(const RelativeMotion& m, const Eigen::VectorXd& u, double sigma) const;
  double sense(const BarrierContext& context, const Eigen::VectorXd& u) const;
  double rate_, dt_;
};

}  // namespace obs_track
