#include "obs_track/control/one_step_mpc_params.hpp"
#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/vehicles/vehicle_facts.hpp"
#include "obs_track/scenario/run_work.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "obs_track/scenario/scenario_limits.hpp"

namespace obs_track {
namespace {

std::string number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

// Adds `count` units of `unit` plain samples, said as "COUNT WHAT x UNIT".
void add_share(RunWork& w, double count, double unit, const std::string& what) {
  if (!(count > 0.0)) return;
  w.per_sample += count * unit;
  w.optimiser += (w.optimiser.empty() ? "" : " + ") + number(count) + " " + what + " x " + number(unit);
}

// The inner loops beyond the controller's (run_work.hpp): the integrator's cap, the filter's
// grid and polish, the Gramian's window and the barriers' own loops.
void add_inner_loops(const Scenario& s, RunWork& w) {
  const IntegratorParams defaults_integrator;
  add_share(w, static_cast<double>(s.integrator.max_steps - defaults_integrator.max_steps), kIntegratorStepWork,
            "CVODE steps beyond " + number(static_cast<double>(defaults_integrator.max_steps)) + " a sample");
  const double window = std::min<double>(s.scores.gramian_window, w.samples);
  add_share(w, window - ScoreParams{}.gramian_window, kGramianTermWork,
            "Gramian window terms beyond " + number(ScoreParams{}.gramian_window));
  if (s.filter != FilterKind::cbf) return;
  const CbfSolverParams defaults_solver;
  add_share(w, s.cbf.solver.grid - defaults_solver.grid, kFilterGridPointWork,
            "filter grid points beyond " + number(defaults_solver.grid));
  add_share(w, s.cbf.solver.max_evaluations - defaults_solver.max_evaluations, kFilterGridPointWork,
            "filter polish evaluations beyond " + number(defaults_solver.max_evaluations));
  for (const BarrierLoop& loop : enabled_barrier_loops(s.cbf.barriers)) {
    w.per_sample += loop.work_per_sample;
    w.optimiser += (w.optimiser.empty() ? "" : " + ") + std::string(to_string(loop.kind)) + "'s own loop " +
                   number(loop.work_per_sample);
  }
}

}  // namespace

RunWork run_work(const Scenario& s) {
  if (s.is_team()) {
    // A team's sample is every tracker's.
    RunWork team;
    team.per_sample = 0.0;
    for (const Scenario& t : s.trackers) {
      const RunWork w = run_work(t);
      team.samples = w.samples;
      team.per_sample += w.per_sample;
    }
    team.optimiser = number(static_cast<double>(s.trackers.size())) + " trackers";
    return team;
  }
  RunWork w;
  w.samples = std::floor(s.simulation.duration / s.simulation.dt) + 1.0;
  if (s.nominal == NominalKind::observability_mpc) {
    const ObservabilityMpcParams& mpc = s.nominals.of<ObservabilityMpcParams>();
    const double evaluations = mpc.max_evaluations, horizon = mpc.horizon;
    // A vehicle whose MPC integrates its model over the horizon pays per RK4 substep.
    const bool integrated = facts_of(s.vehicle).integrated_prediction;
    if (integrated) {
      const double substeps = std::max(1.0, std::ceil(s.simulation.dt / mpc.prediction_step));
      w.per_sample += evaluations * horizon * substeps * kGliderPredictionSubstepWork;
      w.optimiser = "max_evaluations " + number(evaluations) + " x horizon " + number(horizon) + " x " +
                    number(substeps) + " RK4 substeps x " + number(kGliderPredictionSubstepWork);
    } else {
      w.per_sample += evaluations * horizon * kUnicyclePredictionStepWork;
      w.optimiser = "max_evaluations " + number(evaluations) + " x horizon " + number(horizon) + " x " +
                    number(kUnicyclePredictionStepWork);
    }
  } else if (s.nominal == NominalKind::one_step_mpc && s.nominals.of<OneStepMpcParams>().turn_rate_grid > 41) {
    const double extra = s.nominals.of<OneStepMpcParams>().turn_rate_grid - 41;
    w.per_sample += extra * kTurnRateGridPointWork;
    w.optimiser = number(extra) + " grid points beyond 41 x " + number(kTurnRateGridPointWork);
  }
  add_inner_loops(s, w);
  return w;
}

std::optional<std::string> work_limit_problem(const std::vector<Scenario>& scenarios, double runs_each) {
  double total = 0.0;
  std::size_t costliest = 0;
  std::vector<RunWork> work;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    work.push_back(run_work(scenarios[i]));
    total += runs_each * work.back().total();
    if (work.back().total() > work[costliest].total()) costliest = i;
  }
  if (total <= limits::kMaxSamplesPerCommand) return std::nullopt;
  const RunWork& w = work[costliest];
  std::string what = number(runs_each) + " runs of each of " + std::to_string(scenarios.size()) + " scenario(s) are " +
                     number(total) + " sample-equivalents";
  what += " (the costliest, " + scenarios[costliest].name + ": " + number(w.samples) + " samples x " +
          number(w.per_sample) + " per sample" + (w.optimiser.empty() ? "" : " = 1 + " + w.optimiser) + ")";
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", limits::kMaxSamplesPerCommand);
  return what + ", above the limit of " + limit +
         " samples per command (hours of compute on 2 cores); use fewer seeds, runs, evaluations or inner-loop steps, or pass --force "
         "to lift the limits";
}

}  // namespace obs_track
