#pragma once
// The paper's observability barrier, B = det(O_p)^2 (Eq. 16), with an optional margin:
// h = B - B_min >= 0. With B_min = 0 the set {B >= 0} is the whole space and the barrier only
// slows the approach to D = 0 (the paper's choice); B_min > 0 excludes a neighbourhood of the
// singular set.
//
// On the horizontal relative motion: D = x_r v_yr - y_r v_xr, and since v_r x v_r = 0,
//   D' = p_r x a_r(u) = x_r a_yr(u) - y_r a_xr(u),   B' = 2 D D',
// so the first-order condition (Eq. 17) B' + gamma (B - B_min) >= 0 is drift + w . a_r(u) with
// w = 2 D (-y_r, x_r, 0): affine in u for the unicycle (Eq. 17 exactly), linear in m0 and
// quadratic in the tail angle for the glider (Eq. 22). A vehicle whose horizontal relative
// velocity depends on u is refused (D' would then hold a velocity term the derivation above
// does not have).
//
// With input turn_rate (DetOpInput) the barrier uses the vehicle's quasi-steady turn model
// instead (Vehicle::steady_turn_motion): it acts through the turn it commands, as the
// unicycle's does through its turn rate, not through the side force of this instant. A
// quasi-steady model, not the plant's derivative, so it carries no invariance guarantee; a
// vehicle without that model is refused.

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier_params.hpp"

namespace obs_track {

class DetOpBarrier final : public Barrier {
 public:
  DetOpBarrier(double gamma, double margin, BarrierSoftness softness, DetOpInput input = DetOpInput::acceleration,
               double turn_gain = 1.9)
      : Barrier(softness), gamma_(gamma), margin_(margin), input_(input), turn_gain_(turn_gain) {}
  const char* name() const override { return "det_op"; }
  BarrierCondition condition(const BarrierContext& context) const override;

 private:
  double gamma_;
  double margin_;
  DetOpInput input_;
  double turn_gain_;  // 1/m, for input turn_rate
};

}  // namespace obs_track
