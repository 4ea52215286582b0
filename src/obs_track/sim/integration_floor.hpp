#pragma once
// The integrator's floor of a run: the plant alone, driven by the run's recorded inputs with a
// zero-order hold, through the same CvodeIntegrator (the scenario's tolerances and method, the
// plant's root function, CVodeReInit at every sample) and nothing else: no measurement, no
// estimator, no controller, no record. No run of the closed loop can be cheaper than this, so
// `obs_track bench` prints each run's time over it: how much the loop adds to the ODE solve.

#include <Eigen/Core>
#include <vector>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/cvode_integrator.hpp"

namespace obs_track {

struct FloorResult {
  double seconds = 0.0;        // wall clock of the integration loop alone
  Eigen::VectorXd final_state; // the plant's state after the last input (for checks)
  IntegratorStats integrator;
};

// Integrates the scenario's plant from `initial_state` at t = 0, holding inputs[k] over
// [k dt, (k + 1) dt]. The vehicle and its plant are built before the clock starts.
// Throws IntegrationError as a run would.
FloorResult integrate_recorded_inputs(const Scenario& scenario, const Eigen::VectorXd& initial_state,
                                      const std::vector<Eigen::VectorXd>& inputs);

}  // namespace obs_track
