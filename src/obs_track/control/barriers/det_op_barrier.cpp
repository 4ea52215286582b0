#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier_part.hpp"

#include <optional>
#include <stdexcept>

#include "obs_track/control/barriers/motion_condition.hpp"

namespace obs_track {

BarrierCondition DetOpBarrier::condition(const BarrierContext& ctx) const {
  std::optional<RelativeMotion> turn;
  if (input_ == DetOpInput::turn_rate) {
    turn = ctx.vehicle.steady_turn_motion(ctx.feedback, turn_gain_);
    if (!turn)
      throw std::runtime_error(std::string("barrier det_op: input turn_rate needs a steady-turn model, which vehicle ") +
                               ctx.vehicle.name() + " does not offer");
  }
  const RelativeMotion& m = turn ? *turn : ctx.motion;
  require_input_free_horizontal_velocity(m, name());
  const double x = m.position.x(), y = m.position.y();
  const double D = x * m.velocity.y() - y * m.velocity.x();
  const double value = D * D - margin_;
  return motion_condition(m, value, gamma_ * value, 2.0 * D * Eigen::Vector3d(-y, x, 0.0));
}

std::unique_ptr<Barrier> DetOpBarrierPart::build(const Params& p, const BarrierBuildContext& c) {
  return std::make_unique<DetOpBarrier>(c.gamma, p.margin, softness_of(p), p.input, c.det_op_turn_gain);
}

// The spelling of the key's values in scenario files.
const char* to_string(DetOpInput input) {
  switch (input) {
    case DetOpInput::acceleration: return "acceleration";
    case DetOpInput::turn_rate: return "turn_rate";
  }
  return "?";
}

}  // namespace obs_track
