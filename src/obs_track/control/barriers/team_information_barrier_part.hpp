#pragma once
// The team observability barrier as a registered part (barrier_registry.hpp): the team's range
// information about the target's position kept above a share of the best geometry's
// (docs/model/barriers.md, "Team barriers").

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/team_information_barrier_params.hpp"

namespace obs_track {

struct TeamInformationBarrierPart {
  using Params = TeamInformationBarrierParams;
  static constexpr const char* description =
      "a team's observability of the target: the determinant of the trackers' range information about its "
      "position, sum of u_k u_k^T over the lines of sight, kept above `level` times its largest value N^2 / 4 "
      "(trackers evenly spread), ahead with the input held (docs/model/barriers.md, \"Team barriers\"); a team's only";
  static constexpr RangeBound range_bound = RangeBound::none;
  static constexpr VehicleCapability needs = VehicleCapability::none;
  static constexpr bool needs_team = true;

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    k.boolean("enabled", p.enabled, "enforce this barrier (a team's trackers only)");
    k.real("level", p.level, KeyRange::unit_interval, "1",
           "the least det(sum u_k u_k^T) kept, as a share of N^2 / 4 (its value with the trackers evenly spread)");
    declare_horizon(k, p.horizon, "how far ahead, with the input held, the information is asked (at least simulation.dt)");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
