// The AUV's parts of a run (AuvPart::build): the vehicle, its start, the noise of its four
// measurements, its EKF and its nominal tracker. The composition root (sim/build_parts.cpp)
// adds the target and the safety filter.

#include "obs_track/vehicles/auv/auv_part.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/auv/auv.hpp"
#include "obs_track/vehicles/auv/auv_ekf.hpp"
#include "obs_track/vehicles/auv/auv_one_step_mpc.hpp"

namespace obs_track {

void AuvPart::build(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const AuvSpec& auv = spec_of<AuvPart>(sc);
  const InitialConditions& initial = sc.initial;
  const Eigen::Vector2d rel0(initial.relative_position[0], initial.relative_position[1]);
  parts.vehicle = std::make_unique<Auv>(auv.vehicle);
  parts.initial_state.resize(5);
  parts.initial_state << target0.position.x() + rel0.x(), target0.position.y() + rel0.y(), auv.initial.depth,
      initial.heading, initial.speed;
  const AuvNoiseParams& n = auv.noise;
  parts.noise_std = Eigen::Vector4d(n.range_std, n.depth_std, n.heading_std, n.speed_std);
  const Eigen::Vector2d guess = rel0 + Eigen::Vector2d(initial.estimate_offset[0], initial.estimate_offset[1]);
  parts.estimator = std::make_unique<AuvEkf>(auv.ekf, auv.vehicle.speed_max,
                                             Eigen::Vector4d(guess.x(), guess.y(), initial.heading, initial.speed),
                                             target0.depth);
  parts.nominal = std::make_unique<AuvOneStepMpc>(sc.nominals.of<OneStepMpcParams>(), auv.depth, sc.simulation.dt);
}

}  // namespace obs_track
