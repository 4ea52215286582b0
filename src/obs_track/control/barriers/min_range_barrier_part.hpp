#pragma once
// The minimum-range safety barrier as a registered part (barrier_registry.hpp): its
// parameters, keys and builder (min_range_barrier.cpp).

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/min_range_barrier_params.hpp"

namespace obs_track {

struct MinRangeBarrierPart {
  using Params = MinRangeBarrierParams;
  static constexpr const char* description =
      "safety: h = range^2 - distance^2 >= 0, exponential CBF (relative degree 2)";
  static constexpr RangeBound range_bound = RangeBound::lower;
  static constexpr VehicleCapability needs = VehicleCapability::acceleration_input;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    declare_safety_distance(k, p);
    k.real("rate", p.rate, barrier_bounds::kRate, "1/s", "double pole of the exponential CBF");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
