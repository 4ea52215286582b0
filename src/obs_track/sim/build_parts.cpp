// Builds a run's parts from a validated scenario: the composition root. The vehicle's own parts
// (the vehicle, its start, noise, EKF and nominal controller) its registered part builds
// (Part::build, vehicles/vehicle_registry.hpp); the target path, the barriers and the filter are
// built here for every vehicle. Each choice is exhaustive (generated cases, or a switch under
// -Wswitch), so a new kind cannot silently run a default.

#include <stdexcept>
#include <string>

#include "obs_track/control/barriers/backup_set_barrier.hpp"
#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/unsupported_nominal.hpp"

namespace obs_track {

void throw_unsupported_nominal(const Scenario& sc) {
  throw std::invalid_argument(std::string("build_parts: vehicle.type ") + to_string(sc.vehicle) +
                              " has no nominal controller " + to_string(sc.nominal));
}

namespace {

template <class Params>
BarrierSoftness softness(const Params& p) {
  return {p.soft, p.penalty};
}

// The enabled barriers, in a fixed order (the order of their columns): the observability
// barriers, then the safety barrier. The same list for every vehicle: each barrier is written
// against the vehicle's relative motion (control/barriers/), `covariance` against the
// estimator's covariance model.
BarrierList barriers(const Scenario& sc, const Estimator& estimator) {
  const BarrierParams& b = sc.cbf.barriers;
  BarrierList list;
  if (b.det_op.enabled) {
    // Only a vehicle whose det_op barrier reads the tail (Part::det_op_input) has a turn gain.
    const double turn_gain = visit_vehicle(sc.vehicle, [&]<class Part>(Part) {
      if constexpr (Part::det_op_input) return Part::det_op_turn_gain(sc);
      else return 0.0;
    });
    list.push_back(std::make_unique<DetOpBarrier>(sc.cbf.gamma, b.det_op.margin, softness(b.det_op), b.det_op.input,
                                                  turn_gain));
  }
  if (b.inverse_condition.enabled)
    list.push_back(std::make_unique<InverseConditionBarrier>(sc.cbf.gamma, b.inverse_condition.threshold,
                                                             softness(b.inverse_condition)));
  if (b.covariance.enabled)
    list.push_back(std::make_unique<CovarianceBarrier>(estimator.covariance_model(sc.simulation.dt),
                                                       b.covariance.trace_max, b.covariance.rate, softness(b.covariance)));
  if (b.min_range.enabled)
    list.push_back(std::make_unique<MinRangeBarrier>(b.min_range.distance, b.min_range.buffer, b.min_range.rate,
                                                     softness(b.min_range), b.min_range.estimate_sigmas));
  if (b.stopping_distance.enabled) {
    const StoppingDistanceBarrierParams& p = b.stopping_distance;
    list.push_back(std::make_unique<StoppingDistanceBarrier>(p.distance, p.buffer, p.gain, softness(p), p.estimate_sigmas,
                                                             p.braking_scale, p.speed_margin));
  }
  if (b.backup_set.enabled) {
    const BackupSetBarrierParams& p = b.backup_set;
    list.push_back(std::make_unique<BackupSetBarrier>(
        BackupSetSettings{p.distance, p.buffer, p.estimate_sigmas, p.gain, p.horizon, p.step, p.law, p.condition,
                          sc.simulation.dt}, softness(p)));
  }
  return list;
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

}  // namespace

LoopParts build_parts(const Scenario& sc) {
  LoopParts parts;
  parts.target = make_target_path(sc.target);
  const TargetState target0 = parts.target->at(0.0);
  visit_vehicle(sc.vehicle, [&]<class Part>(Part) { Part::build(sc, target0, parts); });
  parts.filter = filter(sc, parts);
  return parts;
}

}  // namespace obs_track
