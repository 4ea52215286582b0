#pragma once
// The maximum-range safety barrier as a registered part (barrier_registry.hpp): its
// parameters, keys and builder (max_range_barrier.cpp).

#include "obs_track/control/barriers/barrier_part.hpp"

namespace obs_track {

// h = distance^2 - ||p_r||^2, exponential CBF. The default pole is slow (0.2 /s, min_range's is
// 1 /s): the barrier does not see the input limits, and with a fast pole the glider, which turns
// and changes depth slowly, is asked too late to turn back and leaves the bound (measured over 20
// seeds at the farthest its free run strays: 43 samples out at 1 /s on seed 2, none at 0.2 /s;
// the unicycle none at either). docs/model/barriers.md, "max_range".
struct MaxRangeBarrierParams {
  bool enabled = false;
  double distance = 10.0;          // m: an acoustic modem's reach, a tether's length
  double buffer = 0.03;            // m, taken off distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double rate = 0.2;               // lambda, 1/s: a slow pole (below)
  bool soft = false;
  double penalty = 1e4;
};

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
