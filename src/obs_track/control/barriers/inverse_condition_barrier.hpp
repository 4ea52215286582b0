#pragma once
// The inverse condition number of O_p (paper Eq. 15) as a barrier, the alternative the paper
// names in Section IV-E: h = c - c_min >= 0 with c = sigma_min / sigma_max of the horizontal
// O_p = [[x_r, y_r], [v_xr, v_yr]].
//
// Derivative. For a 2x2 matrix sigma_max sigma_min = |D| (D = det O_p) and
// sigma_max^2 + sigma_min^2 = F = ||O_p||_F^2, so g = |D| / F = c / (1 + c^2), which is
// increasing in c on [0, 1]; hence dc/dg = (1 + c^2)^2 / (1 - c^2) and
//   dc/dt = (1 + c^2)^2 / (1 - c^2) * (sign(D) D' F - |D| F') / F^2,
// with D' = p_r x a_r (v_r x v_r = 0) = (-y_r, x_r) . a_r and F' = 2 p_r . v_r + 2 v_r . a_r,
// so dc/dt = drift + w . a_r(u) (control/barriers/motion_condition.hpp): affine for the
// unicycle, linear in m0 and quadratic in delta for the glider. The condition is
// dc/dt + gamma (c - c_min) >= 0. A horizontal velocity that depends on u is refused, as for
// det_op.
// c has a kink at D = 0 (|D|; sign(0) is taken as +1, the one-sided derivative that needs D to
// grow) and an infinite slope at c = 1 (its maximum), where 1 - c^2 is floored at 1e-6: far
// from the boundary whenever c_min < 0.999, where the gain's size does not matter.

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_params.hpp"

namespace obs_track {

class InverseConditionBarrier final : public Barrier {
 public:
  InverseConditionBarrier(double gamma, double threshold, BarrierSoftness softness)
      : Barrier(softness), gamma_(gamma), threshold_(threshold) {}
  const char* name() const override { return "inverse_condition"; }
  BarrierCondition condition(const BarrierContext& context) const override;

 private:
  double gamma_;
  double threshold_;
};

}  // namespace obs_track
