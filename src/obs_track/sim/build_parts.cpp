// Builds a run's parts from a validated scenario. The only place that maps scenario choices
// (vehicle type, controller, filter) to concrete classes.

#include "obs_track/control/unicycle_cbf_filter.hpp"
#include "obs_track/control/unicycle_one_step_mpc.hpp"
#include "obs_track/estimation/unicycle_ekf.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/unicycle.hpp"

namespace obs_track {

LoopParts build_parts(const Scenario& sc) {
  LoopParts parts;
  const Figure8Params& f8 = sc.figure8;
  parts.target = std::make_unique<FigureEight>(f8.amplitude_x, f8.amplitude_y, f8.period,
                                               Eigen::Vector2d(f8.center_x, f8.center_y));
  const TargetState target0 = parts.target->at(0.0);

  // Unicycle: the only vehicle of schema version 1.
  auto unicycle = std::make_unique<Unicycle>(sc.unicycle);
  const Eigen::Vector2d rel0(sc.initial.relative_position[0], sc.initial.relative_position[1]);
  parts.initial_state = Eigen::Vector4d(target0.position.x() + rel0.x(), target0.position.y() + rel0.y(),
                                        sc.initial.heading, sc.initial.speed);
  parts.noise_std = Eigen::Vector3d(sc.noise.range_std, sc.noise.heading_std, sc.noise.speed_std);
  const Eigen::Vector2d offset(sc.initial.estimate_offset[0], sc.initial.estimate_offset[1]);
  const Eigen::Vector4d mean0(rel0.x() + offset.x(), rel0.y() + offset.y(), sc.initial.heading, sc.initial.speed);
  parts.estimator = std::make_unique<UnicycleEkf>(sc.ekf, sc.unicycle.speed_max, mean0);
  parts.nominal = std::make_unique<UnicycleOneStepMpc>(sc.one_step_mpc, sc.simulation.dt);
  if (sc.filter == FilterKind::cbf) {
    parts.filter = std::make_unique<UnicycleCbfFilter>(sc.cbf);
  } else {
    parts.filter = std::make_unique<NoFilter>();
  }
  parts.vehicle = std::move(unicycle);
  return parts;
}

}  // namespace obs_track
