#pragma once
// The observability barrier for the glider (paper Eq. 22, GLIDER.md §7). With the horizontal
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

// The filter takes one hard barrier through the barrier interface (control/barrier.hpp) whose
// condition has the glider's shape: gain zero on r_p1, curvature zero but on the tail angle
// (the det_op barrier, control/barriers/det_op_barrier.hpp). Several barriers, soft ones and
// the unicycle-only barriers are not available for the glider yet.
class GliderCbfFilter final : public SafetyFilter {
 public:
  explicit GliderCbfFilter(std::unique_ptr<Barrier> barrier) : barrier_(std::move(barrier)) {}
  // The paper's filter: det_op with filter.gamma and filter.barriers.det_op.margin.
  GliderCbfFilter(const GliderParams& model, const CbfParams& params);
  const char* name() const override { return "cbf"; }
  FilterResult filter(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal) override;
  std::vector<std::string> barrier_names() const override { return {barrier_->name()}; }

 private:
  // The SLSQP solve (with its linearised start and fallbacks) for c(u) >= 0.
  static FilterResult enforce(const GliderBarrierConstraint& c, const InputBox& box, const Eigen::VectorXd& u_nominal);

  std::unique_ptr<Barrier> barrier_;
};

}  // namespace obs_track
