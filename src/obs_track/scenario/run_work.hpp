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
  double per_sample = 1;  // in plain samples: 1, plus the inner loops' shares
  std::string optimiser;  // how per_sample is made up beyond 1 ("a + b"), "" when it is 1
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
// The other inner loops, each counted beyond its default (a plain sample, measured on the
// defaults, already holds that much) and at its cap where it has one, as the MPC's evaluations
// are: what a run may reach, not what it usually takes. Measured with `obs_track bench` on
// 2026-12-25 (2 cores, idle but for one fuzzer), in units of a 25 us plain sample:
// - a CVODE internal step beyond integrator.max_steps' default of 20000 per sample: 1.06 us
//   (integr_us / cvode_st of Table I's output_cbf), 0.042;
// - a filter grid point beyond filter.solver.grid's default of 48 (curved conditions only):
//   0.2 us (grid 48 against 960 on the glider's backup-set study), 0.008; an SLSQP evaluation of
//   the filter's polish beyond max_evaluations' default of 200 is counted as a grid point (one
//   pass over the rows and the objective; the polish converges long before its cap on every
//   bundled scenario, so its own cost at the cap could not be measured);
// - a term of the empirical Gramian's window beyond scores.gramian_window's default of 10 (up to
//   the run's samples): 1.06 ns (window 10 against 1000 on Table I's output_cbf), 4.2e-5;
// - a barrier's own loop, as its part declares it (Part::work_per_sample: the backup set's
//   rollouts).
inline constexpr double kIntegratorStepWork = 0.042;
inline constexpr double kFilterGridPointWork = 0.008;
inline constexpr double kGramianTermWork = 4.2e-5;

RunWork run_work(const Scenario& scenario);

// Unless the work of `runs_each` runs of every scenario is within limits::kMaxSamplesPerCommand,
// the one-line reason with the exact numbers: "N runs x S samples x C per sample (...) =
// W sample-equivalents, above the limit of 2e+08 ...; pass --force to lift the limits".
std::optional<std::string> work_limit_problem(const std::vector<Scenario>& scenarios, double runs_each);

}  // namespace obs_track
