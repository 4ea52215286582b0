// The glider's parts of a run (GliderPart::build): the gliding robotic fish's model, its start in
// the steady glide of its trim inputs, the noise of its measurements, its EKF and its nominal
// controller (backstepping, or the observability MPC on the backstepping's depth and pitch laws).

#include "obs_track/vehicles/glider/glider_part.hpp"
#include "obs_track/vehicles/glider/glider_backstepping.hpp"
#include "obs_track/vehicles/glider/glider_observability_mpc.hpp"
#include "obs_track/vehicles/glider/glider_ekf.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/unsupported_nominal.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/settled_glide_cache.hpp"

namespace obs_track {

void GliderPart::build(const Scenario& sc, const TargetState& target0, LoopParts& parts) {
  const Eigen::Vector2d rel0(sc.initial.relative_position[0], sc.initial.relative_position[1]);
  const GliderSpec& g = spec_of<GliderPart>(sc);
  parts.vehicle = std::make_unique<Glider>(g.vehicle);

  // Start in the steady glide of the trim inputs, turned to the scenario's heading. With slew
  // limits on, the actual inputs start at those trim inputs too, consistent with that glide.
  const GliderInput trim{g.initial.trim_m0, g.initial.trim_rp1, 0.0};
  GliderState s = settled_glide(g.vehicle, trim);
  const Eigen::Vector3d euler = euler_from_rotation(s.rotation);
  s.rotation = rotation_from_euler(euler[0], euler[1], sc.initial.heading);
  s.position = Eigen::Vector3d(target0.position.x() + rel0.x(), target0.position.y() + rel0.y(), g.initial.depth);
  parts.initial_state.resize(glider_state_size(g.vehicle));
  pack_glider_state(s, parts.initial_state.data());
  if (g.vehicle.actuators.slew_limits) pack_glider_actuators(trim, parts.initial_state.data());

  const GliderNoiseParams& n = g.noise;
  parts.noise_std.resize(11);
  parts.noise_std << n.range_std, n.depth_std, n.attitude_std, n.attitude_std, n.attitude_std, n.velocity_std,
      n.velocity_std, n.velocity_std, n.rate_std, n.rate_std, n.rate_std;
  parts.estimator = std::make_unique<GliderEkf>(g.ekf, rel0 + Eigen::Vector2d(sc.initial.estimate_offset[0], sc.initial.estimate_offset[1]), target0.depth);
  // The controllers of GliderPart::nominals (a scenario naming another is refused at the key).
  if (sc.nominal == NominalKind::observability_mpc)
    parts.nominal = std::make_unique<GliderObservabilityMpc>(g.vehicle, g.backstepping, sc.nominals.of<ObservabilityMpcParams>(),
                                                             sc.simulation.dt, g.initial.depth);
  else if (sc.nominal == NominalKind::backstepping)
    parts.nominal = std::make_unique<GliderBackstepping>(g.vehicle, g.backstepping, sc.simulation.dt, g.initial.depth);
  else
    throw_unsupported_nominal(sc);
}

}  // namespace obs_track
