#pragma once
// The paper's observability barrier as a registered part (barrier_registry.hpp): its
// parameters, keys and builder (det_op_barrier.cpp). The barrier itself: det_op_barrier.hpp.

#include <array>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/det_op_barrier_params.hpp"

namespace obs_track {

struct DetOpBarrierPart {
  using Params = DetOpBarrierParams;
  static constexpr const char* description =
      "the paper's h = B - margin, B = det(O_p)^2 (Eq. 16), first order: dh/dt + gamma h >= 0";
  static constexpr RangeBound range_bound = RangeBound::none;
  static constexpr VehicleCapability needs = VehicleCapability::acceleration_input;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions& options) {
    k.boolean("enabled", p.enabled, "enforce this barrier");
    k.real("margin", p.margin, KeyRange::non_negative, "(m^2/s)^2",
           "B_min: 0 is the paper's barrier; > 0 excludes a band around D = 0");
    declare_softness(k, p);
    if (options.det_op_input) {
      k.choice("input", p.input, kDetOpInputs,
               "how D' sees the tail: acceleration (the paper's, from the model's body acceleration at "
               "this sample: the tail's instantaneous side force) or turn_rate (the horizontal "
               "acceleration as the steady turn V_h (G V_h delta), G = controller.backstepping.turn_gain)");
    }
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
