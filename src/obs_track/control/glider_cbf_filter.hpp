#pragma once
// The observability barrier for the glider (paper Eq. 22, docs/model/glider.md, "Barrier"). With the horizontal
// relative position and velocity, B = D^2, D = x_r v_yr - y_r v_xr, and
// D' = x_r a_yr - y_r a_xr with a_r = [R (w x v + v')]_xy - a_ta. The body acceleration v' is
// linear in m0 and quadratic in the tail angle delta (drag ~ delta^2) and free of r_p1, so
//   c(u) = dB/dt + gamma B = c0 + c_m m0 + c_d delta + c_dd delta^2 >= 0
// is not a QP. It is solved as
//   min sum_i ((u_i - u_nom_i) / u_i,max)^2  s.t.  c(u) >= 0, u in the box
// by NLopt SLSQP, started from the exact solution of the problem linearised in delta about
// the nominal (a halfspace-box QP). The coefficients of c are exact: v' is evaluated at three
// tail angles and one buoyancy, which determines a quadratic in delta and a line in m0.

#include <memory>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/controller.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

// c(u) = c0 + c_m m0 + c_d delta + c_dd delta^2, and B and D at the same state.
struct GliderBarrierConstraint {
  double c0 = 0, c_m = 0, c_d = 0, c_dd = 0;
  double D = 0, B = 0;
  double value(double m0, double delta) const { return c0 + c_m * m0 + c_d * delta + c_dd * delta * delta; }
};

// At a glider feedback state (vehicles/glider.hpp layout) and the target's motion.
// With a margin B_min (filter.barriers.det_op.margin) the class-K term is gamma (B - B_min).
GliderBarrierConstraint glider_barrier_constraint(const GliderParams& model, const Feedback& feedback, double gamma,
                                                  double margin = 0.0);

// The filter takes a list of barriers through the barrier interface (control/barrier.hpp). Every
// glider barrier's condition has the shape above, linear in m0, quadratic in delta and free of
// r_p1 (control/barriers/glider_relative_motion.hpp), so the problem stays two-dimensional:
//   min sum_i ((u_i - u_nom_i) / u_i,max)^2 + sum_soft penalty_j s_j^2
//   s.t. c_j(m0, delta) >= 0 (hard), c_j(m0, delta) + s_j >= 0 (soft), u in the box.
// For a fixed tail angle every row is linear in m0, and the problem in m0 and the slacks is
// solved exactly (an active-set QP, math/small_qp.hpp). Because each c_j is quadratic in delta,
// the feasible set can come in two pieces, where SLSQP alone may stop in the wrong one; so the
// filter takes the exact best m0 at 49 tail angles across the box (and the nominal one), then
// polishes with NLopt SLSQP (a slack variable per soft row) from the best of them and from the
// exact solution of the problem linearised in delta about the nominal. It applies the cheapest
// point found that meets every hard condition. (tests/test_glider_barriers.cpp checks it against
// a 301 x 301 grid.)
//
// With a single hard barrier (the paper's det_op) the original one-constraint solve is used,
// unchanged, so Tables II and III stay bit-identical.
//
// Infeasible (no point found that meets every hard condition): as for the unicycle
// (multi_barrier_filter.hpp), observability is given up first: the hard observability rows
// become soft with penalty 1e6 on the condition divided by its reach over the box
// (max(|c_m| m0_max, |c_d| delta_max, |c_dd| delta_max^2)), min_range staying hard; if that
// fails too, every row is relaxed. The step is reported infeasible.
class GliderCbfFilter final : public SafetyFilter {
 public:
  explicit GliderCbfFilter(BarrierList barriers);
  explicit GliderCbfFilter(std::unique_ptr<Barrier> barrier);
  // The paper's filter: det_op with filter.gamma and filter.barriers.det_op.margin.
  GliderCbfFilter(const GliderParams& model, const CbfParams& params);
  const char* name() const override { return "cbf"; }
  FilterResult filter(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal) override;
  std::vector<std::string> barrier_names() const override;

 private:
  // The SLSQP solve (with its linearised start and fallbacks) for one hard c(u) >= 0.
  static FilterResult enforce(const GliderBarrierConstraint& c, const InputBox& box, const Eigen::VectorXd& u_nominal);
  // Several barriers, or soft ones.
  FilterResult enforce_all(const std::vector<BarrierCondition>& conditions, const InputBox& box,
                           const Eigen::VectorXd& u_nominal) const;

  BarrierList barriers_;
};

}  // namespace obs_track
