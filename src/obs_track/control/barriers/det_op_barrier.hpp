#pragma once
// The paper's observability barrier, B = det(O_p)^2 (Eq. 16), with an optional margin:
// h = B - B_min >= 0. With B_min = 0 the set {B >= 0} is the whole space and the barrier only
// slows the approach to D = 0 (the paper's choice); B_min > 0 excludes a neighbourhood of the
// singular set. First order (B is relative degree 1 in u, Eq. 17): the condition is
//   Lf B + Lg B u + gamma (B - B_min) >= 0.

#include "obs_track/control/barrier.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

class UnicycleDetOpBarrier final : public Barrier {
 public:
  UnicycleDetOpBarrier(double gamma, double margin, BarrierSoftness softness)
      : Barrier(softness), gamma_(gamma), margin_(margin) {}
  const char* name() const override { return "det_op"; }
  BarrierCondition condition(const Feedback& feedback) const override;

 private:
  double gamma_;
  double margin_;
};

// The same barrier for the glider (paper Eq. 22, docs/model/glider.md, "Barrier"): D' is linear in the buoyancy
// m0, free of the movable mass r_p1 and quadratic in the tail angle delta, so the condition
// dB/dt + gamma (B - B_min) >= 0 is drift + gain . u + c_dd delta^2 >= 0 with
// gain = (c_m, 0, c_d) and curvature diag(0, 0, 2 c_dd) (control/glider_cbf_filter.hpp).
//
// With input turn_rate (DetOpInput) the relative acceleration is modelled instead as the steady
// turn the tail sets up: a_h = V_h psi' n with psi' = G V_h delta (G the course law's turn gain,
// 1/m), n the unit normal to the horizontal velocity, the speed's change neglected. Then
//   D' = G V_h^2 delta (p_r . t) - p_r x a_ta,   t = v_h / V_h,
// affine in delta and free of m0 and r_p1: the barrier acts through the turn it commands, as the
// unicycle's does through its turn rate, not through the side force of this instant. It is a
// quasi-steady model, not the plant's derivative, so it carries no invariance guarantee.
class GliderDetOpBarrier final : public Barrier {
 public:
  GliderDetOpBarrier(const GliderParams& model, double gamma, double margin, BarrierSoftness softness,
                     DetOpInput input = DetOpInput::acceleration, double turn_gain = 1.9)
      : Barrier(softness), model_(model), gamma_(gamma), margin_(margin), input_(input), turn_gain_(turn_gain) {}
  const char* name() const override { return "det_op"; }
  BarrierCondition condition(const Feedback& feedback) const override;

 private:
  GliderParams model_;
  double gamma_;
  double margin_;
  DetOpInput input_;
  double turn_gain_;
};

}  // namespace obs_track
