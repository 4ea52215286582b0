#pragma once
// The bearing-rate barrier as a registered part (barrier_registry.hpp): its parameters, keys and
// builder (bearing_rate_barrier.cpp).

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/bearing_rate_barrier_params.hpp"

namespace obs_track {

struct BearingRatePart {
  using Params = BearingRateBarrierParams;
  static constexpr const char* description =
      "observability from range with the target's velocity unknown: the line of sight keeps turning, "
      "|p_r x v_r| / ||p_r||^2 >= rate, ahead with the input held (docs/model/barriers.md, \"Bearing rate\")";
  static constexpr RangeBound range_bound = RangeBound::none;
  // Written over the relative motion one sample ahead, so it takes an input in the velocity as
  // well as one in the acceleration.
  static constexpr VehicleCapability needs = VehicleCapability::none;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    k.boolean("enabled", p.enabled, "enforce this barrier");
    k.real("rate", p.rate, KeyRange::positive.at_most(10.0, "rad/s: faster than any vehicle turns about a target"),
           "rad/s", "the least line-of-sight rate |p_r x v_r| / ||p_r||^2 kept ahead");
    declare_horizon(k, p.horizon,
                    "how far ahead, with the input held, the rate is asked (at least simulation.dt): long enough for a "
                    "turn to show");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
