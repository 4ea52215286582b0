#pragma once
// The work of a command as one product, not factor by factor: horizon x evaluations x samples
// x runs (seeds x grid points) is what costs days, while each factor alone can be modest. The
// unit is one plain sample (the plant, the EKF and the filter of one control step, 25 to 80 us
// on one core); a sample of the observability MPC costs its SLSQP evaluations over the horizon
// on top, counted at its cap (max_evaluations), since that is what a run may reach.

#include <optional>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct RunWork {
  double samples = 0;     // t = 0, dt, ..., duration
  double per_sample = 1;  // in plain samples: 1, plus the optimiser's share
  std::string optimiser;  // how per_sample is made up, "" when it is 1
  double total() const { return samples * per_sample; }
};

// Measured (obs_track bench on scenarios/paper/table3, 2 cores): one objective evaluation of the
// unicycle's observability MPC predicts `horizon` steps at about 6 us a step, 0.04 of a plain
// sample; the glider's integrates its model by RK4 in dt / prediction_step substeps with
// central differences, about 9 us per substep, 0.025 of its plain sample. The one-step MPC's
// grid beyond the default 41 points costs about 0.5 us a point, 0.0035 of a plain sample.
inline constexpr double kUnicyclePredictionStepWork = 0.04;
inline constexpr double kGliderPredictionSubstepWork = 0.025;
inline constexpr double kTurnRateGridPointWork = 0.0035;

RunWork run_work(const Scenario& scenario);

// Unless the work of `runs_each` runs of every scenario is within limits::kMaxSamplesPerCommand,
// the one-line reason with the exact numbers: "N runs x S samples x C per sample (...) =
// W sample-equivalents, above the limit of 2e+08 ...; pass --force to lift the limits".
std::optional<std::string> work_limit_problem(const std::vector<Scenario>& scenarios, double runs_each);

}  // namespace obs_track
