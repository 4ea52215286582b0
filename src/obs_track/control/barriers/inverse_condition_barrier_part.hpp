#pragma once
// The inverse-condition-number barrier as a registered part (barrier_registry.hpp): its
// parameters, keys and builder (inverse_condition_barrier.cpp).

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_params.hpp"

namespace obs_track {

struct InverseConditionBarrierPart {
  using Params = InverseConditionBarrierParams;
  static constexpr const char* description =
      "h = sigma_min/sigma_max of O_p - threshold (paper Sec. IV-E), first order with gamma";
  static constexpr RangeBound range_bound = RangeBound::none;
  static constexpr VehicleCapability needs = VehicleCapability::acceleration_input;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    k.boolean("enabled", p.enabled, "enforce this barrier");
    k.real("threshold", p.threshold, KeyRange::unit_interval.below(1.0, "sigma_min / sigma_max is at most 1"), "-",
           "lowest inverse condition number kept");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
