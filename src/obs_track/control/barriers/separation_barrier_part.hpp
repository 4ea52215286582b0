#pragma once
// The separation barrier as a registered part (barrier_registry.hpp): no two trackers of a team
// closer than a distance (docs/model/barriers.md, "Team barriers").

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/separation_barrier_params.hpp"

namespace obs_track {

struct SeparationBarrierPart {
  using Params = SeparationBarrierParams;
  static constexpr const char* description =
      "a team's safety between trackers: no two closer than `distance`, each tracker keeping its distance to "
      "every other ahead with its input held and theirs moving on (docs/model/barriers.md, \"Team barriers\"); "
      "a team's only";
  static constexpr RangeBound range_bound = RangeBound::none;
  static constexpr VehicleCapability needs = VehicleCapability::none;
  static constexpr bool needs_team = true;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    k.boolean("enabled", p.enabled, "enforce this barrier (a team's trackers only)");
    k.real("distance", p.distance, KeyRange::positive.at_most(1e5, "m: a hundred kilometres"), "m",
           "the least distance kept between two trackers, horizontal");
    declare_horizon(k, p.horizon, "how far ahead, with the input held, the distance is asked (at least simulation.dt)");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
