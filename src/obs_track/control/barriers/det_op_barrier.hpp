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
class GliderDetOpBarrier final : public Barrier {
 public:
  GliderDetOpBarrier(const GliderParams& model, double gamma, double margin, BarrierSoftness softness)
      : Barrier(softness), model_(model), gamma_(gamma), margin_(margin) {}
  const char* name() const override { return "det_op"; }
  BarrierCondition condition(const Feedback& feedback) const override;

 private:
  GliderParams model_;
  double gamma_;
  double margin_;
};

}  // namespace obs_track
