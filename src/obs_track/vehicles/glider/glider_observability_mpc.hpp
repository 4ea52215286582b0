#pragma once
// The paper's observability-optimising MPC (Eq. 23) for the glider, Table III columns 3-4:
//   minimise  sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j)
// with O = -B (Eq. 22, the paper's) or O = -C^{-1}(O_p), the target at constant velocity over
// the horizon, and the input box.
//
// What it optimises, and why. Eq. 23 has no depth or pitch term, but a glider moves only while
// it glides: an optimiser free to set the buoyancy m0 and the movable mass r_p1 over a 1 s
// horizon would trade the depth cycle away for a little horizontal speed and sink or surface
// within a minute. So the MPC takes over what decides observability, the horizontal course,
// through the tail angle delta (N decision variables), and keeps the backstepping's depth and
// pitch channels (docs/model/glider.md, "Backstepping") for m0 and r_p1: over the horizon they are held at the
// backstepping's values; at the sample they are recomputed for the optimised delta_0, as the
// backstepping computes them for its own tail angle.
//
// Prediction: the full 18-state model (docs/model/glider.md; vehicles/glider/glider_model.hpp) from the
// feedback state (relative position, measured depth, attitude, velocities and rates), by
// classical RK4 with steps of dt / ceil(dt / prediction_step), the inputs held over each
// sample; R is not re-orthonormalised inside the 1 s horizon (its drift there is ~1e-12).
// Gradients by central differences (step 1e-6 rad; method fast: forward differences, step
// 1e-7 rad), re-simulating only the part of the horizon each tail angle affects. NLopt SLSQP, warm-started from the shifted previous plan.

#include <vector>

#include "obs_track/control/controller.hpp"
#include "obs_track/vehicles/glider/glider_backstepping.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/vehicles/glider/glider_params.hpp"
#include "obs_track/vehicles/glider/glider_backstepping_params.hpp"

namespace obs_track {

// The horizon's cost at the tail angles `deltas` (size N) from a glider feedback state, with m0
// and r_p1 held; with its gradient when `gradient` is given.
double glider_observability_mpc_cost(const GliderParams& model, const ObservabilityMpcParams& params,
                                     const Feedback& feedback, double dt, double m0, double rp1,
                                     const std::vector<double>& deltas, std::vector<double>* gradient);

class GliderObservabilityMpc final : public NominalController {
 public:
  GliderObservabilityMpc(const GliderParams& model, const BacksteppingParams& gains,
                         const ObservabilityMpcParams& params, double dt, double initial_depth);
  const char* name() const override { return "observability_mpc"; }
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;
  SolverReport last_solve() const override { return report_; }

  // The optimised tail angles of the last call (for tests).
  const std::vector<double>& plan() const { return plan_; }
  // The buoyancy m0 and mass position r_p1 held over the last call's horizon (for tests: with
  // plan(), the arguments of glider_observability_mpc_cost).
  double held_m0() const { return held_m0_; }
  double held_rp1() const { return held_rp1_; }

 private:
  GliderParams model_;
  ObservabilityMpcParams params_;
  double dt_;
  GliderBackstepping vertical_;  // the depth and pitch channels (its tail law only warm-starts)
  std::vector<double> plan_;
  double held_m0_ = 0.0, held_rp1_ = 0.0;
  SolverReport report_;
};

}  // namespace obs_track
