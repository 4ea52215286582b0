// Builds a run's parts from a validated scenario. The only place that maps scenario choices
// (vehicle type, controller, filter) to concrete classes; each choice is an exhaustive switch
// (-Wswitch), so a new kind cannot silently run a default.

#include <stdexcept>
#include <string>

#include "obs_track/control/barriers/backup_set_barrier.hpp"
#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/control/glider_backstepping.hpp"
#include "obs_track/control/glider_observability_mpc.hpp"
#include "obs_track/control/unicycle_observability_mpc.hpp"
#include "obs_track/control/unicycle_one_step_mpc.hpp"
#include "obs_track/estimation/glider_ekf.hpp"
#include "obs_track/estimation/unicycle_ekf.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/auv/auv_parts.hpp"
#include "obs_track/vehicles/glider.hpp"
#include "obs_track/vehicles/glider_model.hpp"
#include "obs_track/vehicles/settled_glide_cache.hpp"
#include "obs_track/vehicles/unicycle.hpp"

namespace obs_track {

namespace {

Eigen::Vector2d vec2(const std::array<double, 2>& a) { return Eigen::Vector2d(a[0], a[1]); }

// A nominal controller the vehicle has none of. The schema refuses such a scenario with a
// located error (controller.nominal: "expected a nominal controller of vehicle.type ..."), so
// reaching this is a bug in the caller, who built a Scenario by hand.
[[noreturn]] void unsupported(const Scenario& sc) {
  throw std::invalid_argument(std::string("build_parts: vehicle.type ") + to_string(sc.vehicle) +
                              " has no nominal controller " + to_string(sc.nominal));
}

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
  if (b.det_op.enabled)
    list.push_back(std::make_unique<DetOpBarrier>(sc.cbf.gamma, b.det_op.margin, softness(b.det_op), b.det_op.input,
                                                  sc.backstepping.turn_gain));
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
        BackupSetSettings{p.distance, p.buffer, p.estimate_sigmas, p.gain, p.horizon, p.step, p.law}, softness(p)));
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

void build_unicycle(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const Eigen::Vector2d rel0 = vec2(sc.initial.relative_position);
  parts.vehicle = std::make_unique<Unicycle>(sc.unicycle);
  parts.initial_state = Eigen::Vector4d(target0.position.x() + rel0.x(), target0.position.y() + rel0.y(),
                                        sc.initial.heading, sc.initial.speed);
  parts.noise_std = Eigen::Vector3d(sc.noise.range_std, sc.noise.heading_std, sc.noise.speed_std);
  const Eigen::Vector2d guess = rel0 + vec2(sc.initial.estimate_offset);
  parts.estimator = std::make_unique<UnicycleEkf>(sc.ekf, sc.unicycle.speed_max,
                                                  Eigen::Vector4d(guess.x(), guess.y(), sc.initial.heading, sc.initial.speed));
  switch (sc.nominal) {
    case NominalKind::observability_mpc:
      parts.nominal = std::make_unique<UnicycleObservabilityMpc>(sc.observability_mpc, sc.unicycle, sc.simulation.dt);
      break;
    case NominalKind::one_step_mpc:
      parts.nominal = std::make_unique<UnicycleOneStepMpc>(sc.one_step_mpc, sc.simulation.dt);
      break;
    case NominalKind::backstepping: unsupported(sc);
  }
}

void build_glider(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const Eigen::Vector2d rel0 = vec2(sc.initial.relative_position);
  parts.vehicle = std::make_unique<Glider>(sc.glider);

  // Start in the steady glide of the trim inputs, turned to the scenario's heading. With slew
  // limits on, the actual inputs start at those trim inputs too, consistent with that glide.
  const GliderInput trim{sc.glider_initial.trim_m0, sc.glider_initial.trim_rp1, 0.0};
  GliderState s = settled_glide(sc.glider, trim);
  const Eigen::Vector3d euler = euler_from_rotation(s.rotation);
  s.rotation = rotation_from_euler(euler[0], euler[1], sc.initial.heading);
  s.position = Eigen::Vector3d(target0.position.x() + rel0.x(), target0.position.y() + rel0.y(), sc.glider_initial.depth);
  parts.initial_state.resize(glider_state_size(sc.glider));
  pack_glider_state(s, parts.initial_state.data());
  if (sc.glider.actuators.slew_limits) pack_glider_actuators(trim, parts.initial_state.data());

  const GliderNoiseParams& n = sc.glider_noise;
  parts.noise_std.resize(11);
  parts.noise_std << n.range_std, n.depth_std, n.attitude_std, n.attitude_std, n.attitude_std, n.velocity_std,
      n.velocity_std, n.velocity_std, n.rate_std, n.rate_std, n.rate_std;
  parts.estimator = std::make_unique<GliderEkf>(sc.glider_ekf, rel0 + vec2(sc.initial.estimate_offset), target0.depth);
  switch (sc.nominal) {
    case NominalKind::observability_mpc:
      parts.nominal = std::make_unique<GliderObservabilityMpc>(sc.glider, sc.backstepping, sc.observability_mpc,
                                                               sc.simulation.dt, sc.glider_initial.depth);
      break;
    case NominalKind::backstepping:
      parts.nominal = std::make_unique<GliderBackstepping>(sc.glider, sc.backstepping, sc.simulation.dt,
                                                           sc.glider_initial.depth);
      break;
    case NominalKind::one_step_mpc: unsupported(sc);
  }
}


}  // namespace

LoopParts build_parts(const Scenario& sc) {
  LoopParts parts;
  parts.target = make_target_path(sc.target);
  const TargetState target0 = parts.target->at(0.0);
  switch (sc.vehicle) {
    case VehicleKind::unicycle: build_unicycle(sc, target0, parts); break;
    case VehicleKind::glider: build_glider(sc, target0, parts); break;
    case VehicleKind::auv: build_auv_parts(sc.auv, sc.initial, sc.one_step_mpc, sc.simulation.dt, target0, parts); break;
  }
  parts.filter = filter(sc, parts);
  return parts;
}

}  // namespace obs_track
