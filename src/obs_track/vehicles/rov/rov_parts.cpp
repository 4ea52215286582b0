// The ROV's parts of a run (RovPart::build): the vehicle, its start, the noise of its seven
// measurements, its EKF and its nominal tracker. The composition root (sim/build_parts.cpp)
// adds the target and the safety filter.

#include "obs_track/vehicles/rov/rov_part.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/rov/rov.hpp"
#include "obs_track/vehicles/rov/rov_ekf.hpp"
#include "obs_track/vehicles/rov/rov_one_step_mpc.hpp"

namespace obs_track {

void RovPart::build(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const RovSpec& rov = spec_of<RovPart>(sc);
  const InitialConditions& initial = sc.initial;
  const Eigen::Vector2d rel0(initial.relative_position[0], initial.relative_position[1]);
  parts.vehicle = std::make_unique<Rov>(rov.vehicle);
  parts.initial_state = Eigen::VectorXd::Zero(8);
  parts.initial_state << target0.position.x() + rel0.x(), target0.position.y() + rel0.y(), rov.initial.depth,
      initial.heading, initial.speed, 0.0, 0.0, 0.0;
  const RovNoiseParams& n = rov.noise;
  parts.noise_std.resize(7);
  // In the measurement's order: range, depth, heading, yaw rate, u, v, w.
  parts.noise_std << n.range_std, n.depth_std, n.heading_std, n.yaw_rate_std, n.velocity_std, n.velocity_std,
      n.velocity_std;
  const Eigen::Vector2d guess = rel0 + Eigen::Vector2d(initial.estimate_offset[0], initial.estimate_offset[1]);
  parts.estimator = std::make_unique<RovEkf>(rov.ekf, rov.vehicle, Eigen::Vector4d(guess.x(), guess.y(), initial.speed, 0.0),
                                             initial.heading, target0.depth);
  parts.nominal = std::make_unique<RovOneStepMpc>(rov.vehicle, rov.track, initial.heading, sc.simulation.dt);
}

}  // namespace obs_track
