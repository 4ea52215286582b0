#pragma once
// The stopping-distance safety barrier as a registered part (barrier_registry.hpp): its
// parameters, keys and builder (stopping_distance_barrier.cpp). It needs the vehicle's braking
// deceleration.

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier_params.hpp"

namespace obs_track {

struct StoppingDistanceBarrierPart {
  using Params = StoppingDistanceBarrierParams;
  static constexpr const char* description =
      "safety that sees the braking limit: h = range - distance - max(0, v_c)^2 / (2 a_b) >= 0, v_c the "
      "closing speed, a_b the vehicle's braking deceleration; first order: h' + gain h >= 0";
  static constexpr RangeBound range_bound = RangeBound::lower;
  static constexpr VehicleCapability needs = VehicleCapability::braking_deceleration;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    declare_safety_distance(k, p);
    k.real("gain", p.gain, barrier_bounds::kRate, "1/s", "class-K gain of the first-order condition h' + gain h >= 0");
    // Floor: at 1e-200 the stopping term v_c^2 / (2 a_b) swamped the range by 1e198 and the
    // condition lost it, a run closing to 3 cm of a 0.3 m distance with exit 0; at 5e-324 it
    // overflowed (exit 3). Down to 1e-12 the runs are unchanged.
    k.real("braking_scale", p.braking_scale,
           KeyRange::between(1e-6, 1.0, "a millionth of the vehicle's limit, below which v_c^2 / (2 a_b) "
                                        "swamps the range; at most the vehicle's own limit"),
           "-",
           "fraction of the vehicle's braking deceleration a_b the stopping distance budgets; below 1 "
           "leaves the rest for the line of sight turning and the target's own motion");
    k.real("speed_margin", p.speed_margin, KeyRange::non_negative.at_most(100.0, "m/s: beyond any vehicle's speed"),
           "m/s", "v_m: the stopping distance is that of the closing speed v_c + v_m, so that the input "
           "reaches h also at v_c = 0 (and down to -v_m) and the set can be re-entered; costs v_m^2 / (2 a_b) of range");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
