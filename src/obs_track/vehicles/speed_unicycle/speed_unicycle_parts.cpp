// The speed unicycle's parts of a run (SpeedUnicyclePart::build): the vehicle, its start beside
// the target, the noise of its two measurements, its EKF and the pursuit law.

#include "obs_track/vehicles/speed_unicycle/speed_unicycle_part.hpp"

#include "obs_track/control/pursuit_circle.hpp"
#include "obs_track/report/paper_claims.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/unsupported_nominal.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle_ekf.hpp"

namespace obs_track {

void SpeedUnicyclePart::build(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const SpeedUnicycleSpec& spec = spec_of<SpeedUnicyclePart>(sc);
  const Eigen::Vector2d rel0(sc.initial.relative_position[0], sc.initial.relative_position[1]);
  parts.vehicle = std::make_unique<SpeedUnicycle>(spec.vehicle);
  parts.initial_state = Eigen::Vector4d(target0.position.x() + rel0.x(), target0.position.y() + rel0.y(),
                                        sc.initial.heading, sc.initial.speed);
  parts.noise_std = Eigen::Vector2d(spec.noise.range_std, spec.noise.heading_std);
  const Eigen::Vector2d guess = rel0 + Eigen::Vector2d(sc.initial.estimate_offset[0], sc.initial.estimate_offset[1]);
  parts.estimator = std::make_unique<SpeedUnicycleEkf>(spec.ekf, Eigen::Vector3d(guess.x(), guess.y(), sc.initial.heading));
  if (sc.nominal == NominalKind::pursuit_circle)
    parts.nominal = std::make_unique<PursuitCircle>(sc.nominals.of<PursuitCircleParams>(), sc.simulation.dt);
  else
    throw_unsupported_nominal(sc);
}

const std::vector<Claim>& SpeedUnicyclePart::table_claims() {
  static const std::vector<Claim> none;
  return none;
}

}  // namespace obs_track
