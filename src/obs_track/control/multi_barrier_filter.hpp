#pragma once
// The CBF filter with a list of barriers (control/barrier.hpp), all affine in u, enforced in
// one QP (paper Eq. 17 with several rows):
//
//   min ||u - u_nom||^2 + sum_soft penalty_j s_j^2
//   s.t. drift_j + gain_j . u >= 0            (hard barriers)
//        drift_j + gain_j . u + s_j >= 0      (soft barriers; s_j >= 0 holds at the optimum)
//        u in the box (with the speed rows)
//
// solved exactly by active-set enumeration (math/small_qp.hpp). With a single hard barrier
// the one-halfspace breakpoint solver of math/halfspace_box_qp.hpp is used instead: it is
// exact too, and keeps the paper's configuration (det_op alone, no margin) bit-identical to
// the single-barrier filter it replaces.
//
// Infeasible (no box point meets every hard barrier): hard barriers are given up in order of
// rank, observability first. First every hard observability barrier is made soft with a
// large penalty (1e6 on its condition scaled to unit gain, so that its slack is in the inputs'
// units) while the safety barriers stay hard; if that is still infeasible, the safety barriers
// are relaxed the same way. The step is reported infeasible, and each barrier's residual says
// which conditions were not met. With one hard barrier, as before, the box point maximising
// its gain . u is applied.

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/controller.hpp"

namespace obs_track {

class MultiBarrierFilter final : public SafetyFilter {
 public:
  explicit MultiBarrierFilter(BarrierList barriers) : barriers_(std::move(barriers)) {
    conditions_.resize(barriers_.size());
    specs_.reserve(barriers_.size());
  }
  const char* name() const override { return "cbf"; }
  FilterResult filter(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal) override;
  std::vector<std::string> barrier_names() const override;

  // How each barrier enters one QP: a hard row, or a soft row with its slack's penalty.
  struct RowSpec {
    bool soft = false;
    double penalty = 0.0;
    double scale = 1.0;  // the row is divided by this (fallback rows: the gain's norm)
  };

 private:
  BarrierList barriers_;
  // Workspaces kept from step to step, so that a step allocates only what the barriers' and
  // the filter's interfaces return by value.
  std::vector<BarrierCondition> conditions_;
  std::vector<RowSpec> specs_;
};

}  // namespace obs_track
