#pragma once
// The closed loop at the sample rate (docs/model/estimation.md, "Order of a sample"):
//   measure -> estimator update -> nominal controller -> safety filter -> hold u ->
//   integrate the plant over the sample (CVODE) -> estimator predict with the applied u.
// It knows neither the vehicle nor the controllers beyond their interfaces.

#include <memory>
#include <stdexcept>

#include "obs_track/control/controller.hpp"
#include "obs_track/estimation/estimator.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/run_record.hpp"
#include "obs_track/sim/sample_sink.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

// A run that could not finish (integrator or solver failure, non-finite values): it names the
// time and the true state, so that a sweep can mark the run failed and go on.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Everything a run is made of; each run owns its parts (no shared mutable state), so runs can
// go in parallel.
struct LoopParts {
  std::unique_ptr<Vehicle> vehicle;
  std::unique_ptr<TargetPath> target;
  std::unique_ptr<Estimator> estimator;
  std::unique_ptr<NominalController> nominal;
  std::unique_ptr<SafetyFilter> filter;
  Eigen::VectorXd initial_state;  // absolute plant state at t = 0
  Eigen::VectorXd noise_std;      // per measurement channel
};

LoopParts build_parts(const Scenario& scenario);

// A run without its rows: the rows went to the sink as they were made, and the statistics
// were accumulated from them on the way (MetricsAccumulator).
struct RunResult {
  RunLabels labels;
  LoopTimings timings;
  IntegratorStats integrator;
  RunHealth health;
  RunMetrics metrics;
};

// Runs the scenario, handing every sample to `sink` as it is made; the run's memory does not
// grow with its length. Throws RunError; whatever the sink throws passes through unchanged.
RunResult run_closed_loop(const Scenario& scenario, SampleSink& sink);

// The same run with every row kept (tests, the benchmark, short runs).
RunRecord run_closed_loop(const Scenario& scenario);

}  // namespace obs_track
