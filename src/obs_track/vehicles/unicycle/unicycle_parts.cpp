// The unicycle's parts of a run (UnicyclePart::build): the kinematic unicycle (Eq. 18), its start
// beside the target, the noise of its three measurements, its EKF and its nominal controller.

#include "obs_track/vehicles/unicycle/unicycle_part.hpp"
#include "obs_track/vehicles/unicycle/unicycle_observability_mpc.hpp"
#include "obs_track/control/one_step_mpc.hpp"
#include "obs_track/vehicles/unicycle/unicycle_ekf.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/unsupported_nominal.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"

namespace obs_track {

void UnicyclePart::build(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const Eigen::Vector2d rel0(sc.initial.relative_position[0], sc.initial.relative_position[1]);
  parts.vehicle = std::make_unique<Unicycle>(spec_of<UnicyclePart>(sc).vehicle);
  parts.initial_state = Eigen::Vector4d(target0.position.x() + rel0.x(), target0.position.y() + rel0.y(),
                                        sc.initial.heading, sc.initial.speed);
  const UnicycleNoiseParams& n = spec_of<UnicyclePart>(sc).noise;
  parts.noise_std = Eigen::Vector3d(n.range_std, n.heading_std, n.speed_std);
  const Eigen::Vector2d guess = rel0 + Eigen::Vector2d(sc.initial.estimate_offset[0], sc.initial.estimate_offset[1]);
  parts.estimator = std::make_unique<UnicycleEkf>(spec_of<UnicyclePart>(sc).ekf, spec_of<UnicyclePart>(sc).vehicle.speed_max,
                                                  Eigen::Vector4d(guess.x(), guess.y(), sc.initial.heading, sc.initial.speed));
  // The controllers of UnicyclePart::nominals (a scenario naming another is refused at the key).
  if (sc.nominal == NominalKind::observability_mpc)
    parts.nominal = std::make_unique<UnicycleObservabilityMpc>(sc.nominals.of<ObservabilityMpcParams>(), spec_of<UnicyclePart>(sc).vehicle, sc.simulation.dt);
  else if (sc.nominal == NominalKind::one_step_mpc)
    parts.nominal = std::make_unique<OneStepMpc>(sc.nominals.of<OneStepMpcParams>(), sc.simulation.dt);
  else
    throw_unsupported_nominal(sc);
}

}  // namespace obs_track
