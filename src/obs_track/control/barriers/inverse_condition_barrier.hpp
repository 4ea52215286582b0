#pragma once
// The inverse condition number of O_p (paper Eq. 15) as a barrier, the alternative the paper
// names in Section IV-E: h = c - c_min >= 0 with c = sigma_min / sigma_max of
// O_p = [[x_r, y_r], [v_xr, v_yr]].
//
// Derivative. For a 2x2 matrix sigma_max sigma_min = |D| (D = det O_p) and
// sigma_max^2 + sigma_min^2 = F = ||O_p||_F^2, so g = |D| / F = c / (1 + c^2), which is
// increasing in c on [0, 1]; hence dc/dg = (1 + c^2)^2 / (1 - c^2) and
//   dc/dt = (1 + c^2)^2 / (1 - c^2) * (sign(D) D' F - |D| F') / F^2,
// with D' = Lf D + Lg D u (from Eq. 16: Lg B = 2 D Lg D) and
// F' = 2 p_r . v_r + 2 v_r . (a - a_ta), a = u1 (cos psi, sin psi) + v u2 (-sin psi, cos psi):
// both affine in u, so the condition dc/dt + gamma (c - c_min) >= 0 is affine in u.
// c has a kink at D = 0 (|D|; sign(0) is taken as +1, the one-sided derivative that needs D to
// grow) and an infinite slope at c = 1 (its maximum), where 1 - c^2 is floored at 1e-6: far
// from the boundary whenever c_min < 0.999, where the gain's size does not matter.

#include "obs_track/control/barrier.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct InverseConditionRate {
  double c = 0.0;      // sigma_min / sigma_max
  double drift = 0.0;  // dc/dt at u = 0
  Eigen::Vector2d gain = Eigen::Vector2d::Zero();
};

// At the controller-side state [x_r, y_r, psi, v] and the target's motion.
InverseConditionRate unicycle_inverse_condition_rate(const Eigen::Vector4d& relative_state, const TargetState& target);

class UnicycleInverseConditionBarrier final : public Barrier {
 public:
  UnicycleInverseConditionBarrier(double gamma, double threshold, BarrierSoftness softness)
      : Barrier(softness), gamma_(gamma), threshold_(threshold) {}
  const char* name() const override { return "inverse_condition"; }
  BarrierCondition condition(const Feedback& feedback) const override;

 private:
  double gamma_;
  double threshold_;
};

// The same barrier for the glider, on its horizontal O_p (paper Eq. 22): D' = x_r a_yr - y_r a_xr
// and F' = 2 p_r . v_r + 2 v_r . a_r, so dc/dt = drift + w . a_r with the relative acceleration
// a_r(u) of control/barriers/glider_relative_motion.hpp: linear in m0, quadratic in delta.
class GliderInverseConditionBarrier final : public Barrier {
 public:
  GliderInverseConditionBarrier(const GliderParams& model, double gamma, double threshold, BarrierSoftness softness)
      : Barrier(softness), model_(model), gamma_(gamma), threshold_(threshold) {}
  const char* name() const override { return "inverse_condition"; }
  BarrierCondition condition(const Feedback& feedback) const override;

 private:
  GliderParams model_;
  double gamma_;
  double threshold_;
};

}  // namespace obs_track
