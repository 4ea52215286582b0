#pragma once
// The observability-optimising MPC the paper compares the barrier against (paper Eq. 23,
// docs/model/controllers.md, "Observability MPC"): over N held inputs of dt,
//   minimise  sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j),
// O = -B (the paper's) or O = -C^{-1}(O_p),
// with the exact unicycle prediction, the target at constant velocity over the horizon, the
// input box, and speed rows |v_j| <= v_max for every predicted step. Solved by NLopt SLSQP
// with AutoDiff gradients, warm-started from the previous solution shifted by one step.

#include <vector>

#include "obs_track/control/controller.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/vehicles/unicycle/unicycle_params.hpp"

namespace obs_track {

// The horizon's cost at a stacked input [u1_0, u2_0, ..., u1_{N-1}, u2_{N-1}], with its gradient.
double observability_mpc_cost(const ObservabilityMpcParams& params, const Feedback& feedback, double dt,
                              const std::vector<double>& inputs, std::vector<double>* gradient);

class UnicycleObservabilityMpc final : public NominalController {
 public:
  UnicycleObservabilityMpc(const ObservabilityMpcParams& params, const UnicycleParams& limits, double dt)
      : params_(params), limits_(limits), dt_(dt) {}
  const char* name() const override { return "observability_mpc"; }
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;
  SolverReport last_solve() const override { return report_; }

  // The start of the next solve, instead of the shifted previous plan (2 N inputs; tests).
  void warm_start(std::vector<double> plan) { warm_start_ = std::move(plan); }

  const ObservabilityMpcParams& params() const { return params_; }

  // The whole optimised input sequence of the last call (for tests).
  const std::vector<double>& plan() const { return plan_; }

 private:
  ObservabilityMpcParams params_;
  UnicycleParams limits_;
  double dt_;
  std::vector<double> plan_;  // the previous solution: warm start of the next sample
  std::vector<double> warm_start_;
  SolverReport report_;
};

}  // namespace obs_track
