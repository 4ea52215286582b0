// Builds a run's parts from a validated scenario: the composition root. The vehicle's own parts
// (the vehicle, its start, noise, EKF and nominal controller) its registered part builds
// (Part::build, vehicles/vehicle_registry.hpp); the target path, the barriers and the filter are
// built here for every vehicle. Each choice is exhaustive (generated cases, or a switch under
// -Wswitch), so a new kind cannot silently run a default.

#include <stdexcept>
#include <string>

#include "obs_track/targets/target_paths.hpp"
#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/vehicles/vehicle_registry.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/estimation/target_cv_ekf.hpp"
#include "obs_track/estimation/target_singer_ekf.hpp"
#include "obs_track/math/small_qp.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/unsupported_nominal.hpp"

namespace obs_track {

// The CBF filter's QP holds every registered barrier on the vehicle with the most inputs
// (math/small_qp.hpp): a new vehicle or barrier that outgrows it fails to compile here.
static_assert(kMaxVehicleInputs + static_cast<int>(kBarrierCount) <= kSmallQpMaxVariables,
              "raise kSmallQpMaxVariables: a variable per input and a slack per barrier");
static_assert(static_cast<int>(kBarrierCount) + 2 * kMaxVehicleInputs <= kSmallQpMaxRows,
              "raise kSmallQpMaxRows: a row per barrier and two per input bound");

void throw_unsupported_nominal(const Scenario& sc) {
  throw std::invalid_argument(std::string("build_parts: vehicle.type ") + to_string(sc.vehicle) +
                              " has no nominal controller " + to_string(sc.nominal));
}

namespace {

// The enabled barriers, in the registry's order (the order of their columns): each registered
// part builds its own (control/barriers/barrier_registry.hpp). The same list for every vehicle:
// each barrier is written against the vehicle's relative motion (control/barriers/),
// `covariance` against the estimator's covariance model.
BarrierList barriers(const Scenario& sc, const Estimator& estimator) {
  BarrierBuildContext context;
  context.gamma = sc.cbf.gamma;
  context.dt = sc.simulation.dt;
  context.estimator = &estimator;
  // Only a vehicle whose det_op barrier reads the tail (Part::det_op_input) has a turn gain.
  context.det_op_turn_gain = visit_vehicle(sc.vehicle, [&]<class Part>(Part) {
    if constexpr (Part::det_op_input) return Part::det_op_turn_gain(sc);
    else return 0.0;
  });
  return build_enabled_barriers(sc.cbf.barriers, context);
}

// One filter for every vehicle (-Wswitch flags a new FilterKind here, before it could silently
// run unfiltered).
std::unique_ptr<SafetyFilter> filter(const Scenario& sc, const LoopParts& parts) {
  switch (sc.filter) {
    case FilterKind::none: return std::make_unique<NoFilter>();
    case FilterKind::cbf: return std::make_unique<CbfFilter>(barriers(sc, *parts.estimator), *parts.vehicle, sc.cbf.solver);
  }
  throw std::logic_error("build_parts: unknown filter kind");
}

// An estimator of the target (estimation.unknown: target) needs of the vehicle only where its
// range is; it replaces the vehicle's own EKF (-Wswitch flags a new estimator here).
std::unique_ptr<Estimator> target_estimator(const Scenario& sc, const Vehicle& vehicle) {
  switch (sc.estimator) {
    case EstimatorKind::target_cv:
      return std::make_unique<TargetCvEkf>(sc.estimators.of<TargetCvParams>(), vehicle.range_measurement());
    case EstimatorKind::target_singer:
      return std::make_unique<TargetSingerEkf>(sc.estimators.of<TargetSingerParams>(), vehicle.range_measurement());
    case EstimatorKind::ekf: break;
  }
  throw std::logic_error(std::string("build_parts: ") + to_string(sc.estimator) + " is no estimator of the target");
}

}  // namespace

LoopParts build_parts(const Scenario& sc) {
  LoopParts parts;
  parts.target = make_target_path(sc.target);
  const TargetState target0 = parts.target->at(0.0);
  visit_vehicle(sc.vehicle, [&]<class Part>(Part) { Part::build(sc, target0, parts); });
  if (unknown_of(sc.estimator) == EstimationUnknown::target) parts.estimator = target_estimator(sc, *parts.vehicle);
  parts.filter = filter(sc, parts);
  return parts;
}

}  // namespace obs_track
