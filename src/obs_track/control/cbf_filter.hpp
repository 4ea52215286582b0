#pragma once
// The CBF filter: one core for every vehicle and every list of barriers (control/barrier.hpp).
// It changes the nominal input as little as the barriers need (paper Eq. 17 with several rows):
//
//   min  sum_i ((u_i - u_nom_i) / s_i)^2 + sum_soft penalty_j s_j^2
//   s.t. c_j(u) >= 0 (hard),  c_j(u) + s_j >= 0 (soft),  u in the box,
//
// with s_i = 1 (weighting `unit`) or max|bound_i| (weighting `box`), c_j the barrier's condition
// drift + gain . u + u^T C u / 2. At each sample the vehicle's relative motion is computed once
// and handed to every barrier.
//
// Affine conditions (no curvature; the unicycle): the QP is solved exactly, by active-set
// enumeration (math/small_qp.hpp), or with a single hard barrier by the one-halfspace
// breakpoint solver (math/halfspace_box_qp.hpp), which keeps the paper's configuration
// bit-identical.
//
// Curved conditions (the glider's tail angle): the inputs that no condition depends on stay at
// their clamped nominal; the curvature must be diagonal. For fixed values of the curved inputs
// every row is linear in the others, and that problem (with the slacks) is solved exactly. Since
// the feasible set can come in pieces where SLSQP alone may stop in the wrong one, the filter
// takes the exact best at `grid` + 1 values of each curved input across the box (and the
// nominal), then polishes with NLopt SLSQP (a slack per soft row) from the best of them and from
// the exact solution of the problem linearised about the nominal; it applies the cheapest point
// found that meets every hard condition. A single hard curved barrier keeps the earlier
// one-constraint solve (SLSQP from the linearised solution, its answer kept only when it holds);
// on an SLSQP error or a point that does not hold it falls back to the linearised point if it
// holds, else the box point that maximises the condition (with grid_on_solver_error, first to
// the grid-then-polish solve).
//
// Infeasible (no box point found that meets every hard condition): observability is given up
// first: every hard observability barrier becomes soft with `fallback_penalty` on its
// condition divided by its size (the gain's norm for affine rows; its reach over the box,
// max_i(|g_i| b_i, |C_ii| b_i^2 / 2), for curved ones) while the safety barriers (min_range) stay
// hard; if that fails too, they are relaxed the same way. The step is reported infeasible, and
// each barrier's residual says which conditions were not met. (A single hard barrier: the box
// point that maximises its condition is applied.)
//
// Checked conditions (a barrier whose row is a linearisation, Barrier::linearised: backup_set's
// sampled condition): after the solve the applied input is checked against the barrier's exact
// condition (one more rollout); where it fails, the row is re-linearised about that input and the
// problem solved again (twice at most); where it still fails, the input becomes the point nearest
// it, on the segment to each candidate (the barrier's fallback input, the backup law's, and the
// box corner maximising its last row), that meets the check (bisection), the nearest the nominal
// of those, or, if no candidate meets it, the candidate with the largest exact residual. The
// reports then carry the exact residual; a hard row unmet at the applied input makes the step
// infeasible.
//
// No solver error is swallowed: FilterResult::solve records how the SLSQP polishes ended.

#include <vector>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/controller.hpp"
#include "obs_track/control/cbf_solver_params.hpp"

namespace obs_track {

class CbfFilter final : public SafetyFilter {
 public:
  // The vehicle supplies the relative motion; it must outlive the filter (both live in LoopParts).
  CbfFilter(BarrierList barriers, const Vehicle& vehicle, const CbfSolverParams& settings = {});
  const char* name() const override { return "cbf"; }
  FilterResult filter(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal) override;
  void filter_into(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal,
                   FilterResult& out) override;
  std::vector<std::string> barrier_names() const override;
  double safety_distance() const override;
  double safety_max_distance() const override;
  double safety_value(const Feedback& feedback) const override;
  double last_safety_value() const override;
  // Its rows as the last filter_into() left them (affine ones only: a curved condition is refused,
  // std::invalid_argument), the separation barrier's as the pair it keeps.
  bool joint_part(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal,
                  const Eigen::VectorXd& u, JointTracker& out) const override;

  // The conditions of the last filter() call (for tests).
  const std::vector<BarrierCondition>& last_conditions() const { return conditions_; }

  // How each barrier enters one affine QP: a hard row, or a soft row with its slack's penalty.
  struct RowSpec {
    bool soft = false;
    double penalty = 0.0;
    double scale = 1.0;  // the row is divided by this (fallback rows: the gain's norm)
  };

 private:
  // The conditions_ solved (the affine QP or the curved solve).
  void solve_conditions(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal,
                        const RelativeMotion& motion, FilterResult& out);
  // Barriers whose row is a linearisation (Barrier::linearised): the input checked against the
  // exact condition, re-linearised about, and replaced by the barrier's fallback where it fails.
  void check_linearised(const BarrierContext& context, const InputBox& box, const Eigen::VectorXd& u_nominal,
                        const RelativeMotion& motion, FilterResult& out);
  void affine(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal, FilterResult& r);
  FilterResult curved(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal,
                      const RelativeMotion& motion) const;

  BarrierList barriers_;
  const Vehicle* vehicle_;
  CbfSolverParams settings_;
  // Workspaces kept from step to step: with affine conditions (the unicycle's one-barrier
  // HalfspaceBoxQp and several-barrier QP, both with fixed-size storage) a step through
  // filter_into() allocates nothing. (The glider's curved path still allocates.)
  std::vector<BarrierCondition> conditions_;
  std::vector<RowSpec> specs_;
  std::vector<std::size_t> linearised_;  // the barriers with Barrier::linearised()
  Eigen::VectorXd clamped_nominal_;
};

}  // namespace obs_track
