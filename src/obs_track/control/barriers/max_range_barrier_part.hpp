#pragma once
// The maximum-range safety barrier as a registered part (barrier_registry.hpp): its
// parameters, keys and builder (max_range_barrier.cpp).

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/max_range_barrier_params.hpp"

namespace obs_track {

struct MaxRangeBarrierPart {
  using Params = MaxRangeBarrierParams;
  static constexpr const char* description =
      "safety: h = distance^2 - range^2 >= 0 (the range kept below a bound: a modem's reach, a tether), "
      "exponential CBF (relative degree 2)";
  static constexpr RangeBound range_bound = RangeBound::upper;
  static constexpr VehicleCapability needs = VehicleCapability::acceleration_input;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    declare_safety_distance(k, p, "greatest distance to the target on the filter's position", true);
    k.real("rate", p.rate, barrier_bounds::kRate, "1/s", "double pole of the exponential CBF");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
