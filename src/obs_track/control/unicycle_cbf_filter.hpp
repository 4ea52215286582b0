#pragma once
// The exact CBF-QP of paper Eq. (17) for the unicycle: the observability barrier B = D^2 of
// Eq. (16) is affine in u (dB/dt = Lf B + Lg B u), so
//   min ||u - u_nom||^2  s.t.  Lg B u >= -Lf B - gamma B,  u in the box (with speed rows)
// is a single-halfspace box QP, solved exactly. When no box point satisfies the constraint the
// box point maximising Lg B u is applied and the step is reported infeasible.

#include "obs_track/control/controller.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

class UnicycleCbfFilter final : public SafetyFilter {
 public:
  explicit UnicycleCbfFilter(const CbfParams& params) : gamma_(params.gamma) {}
  const char* name() const override { return "cbf"; }
  FilterResult filter(const Feedback& feedback, const InputBox& box,
                      const Eigen::VectorXd& u_nominal) override;

 private:
  double gamma_;
};

}  // namespace obs_track
