// The barrier registry's capability check (control/barriers/barrier_facts.hpp): which enabled
// barriers a vehicle without a capability cannot take. Every bundled vehicle has every
// capability, so this is where a vehicle that lacks one is exercised: with no capability, the
// three barriers that need one are refused, in list order, and only while enabled.

#include <catch2/catch.hpp>

#include <algorithm>

#include "obs_track/control/barriers/barrier_facts.hpp"

using namespace obs_track;

TEST_CASE("a vehicle without a capability refuses exactly the enabled barriers that need it", "[barriers][registry]") {
  BarrierParams b;
  set_enabled(b, BarrierKind::det_op, true);
  set_enabled(b, BarrierKind::stopping_distance, true);
  set_enabled(b, BarrierKind::backup_set, true);
  set_enabled(b, BarrierKind::covariance, true);
  set_enabled(b, BarrierKind::min_range, true);

  const VehicleCapabilities none{};
  CHECK(unsupported_barriers(none, b) ==
        std::vector<BarrierKind>{BarrierKind::covariance, BarrierKind::stopping_distance, BarrierKind::backup_set});

  VehicleCapabilities no_backup{.braking_deceleration = true, .backup_model = false, .covariance_model = true};
  CHECK(unsupported_barriers(no_backup, b) == std::vector<BarrierKind>{BarrierKind::backup_set});
  set_enabled(b, BarrierKind::backup_set, false);  // a barrier left off needs nothing
  CHECK(unsupported_barriers(no_backup, b).empty());

  const VehicleCapabilities all{.braking_deceleration = true, .backup_model = true, .covariance_model = true};
  set_enabled(b, BarrierKind::backup_set, true);
  CHECK(unsupported_barriers(all, b).empty());

  // A vehicle commanded in velocity takes only the barriers that need no acceleration input.
  VehicleCapabilities velocity = all;
  velocity.acceleration_input = false;
  set_enabled(b, BarrierKind::det_op, true);
  set_enabled(b, BarrierKind::min_range, true);
  set_enabled(b, BarrierKind::bearing_rate, true);
  const std::vector<BarrierKind> refused = unsupported_barriers(velocity, b);
  CHECK(std::find(refused.begin(), refused.end(), BarrierKind::det_op) != refused.end());
  CHECK(std::find(refused.begin(), refused.end(), BarrierKind::min_range) != refused.end());
  CHECK(std::find(refused.begin(), refused.end(), BarrierKind::bearing_rate) == refused.end());
  CHECK(missing(velocity, VehicleCapability::acceleration_input) == VehicleCapability::acceleration_input);
  CHECK(missing(velocity, VehicleCapability::none) == VehicleCapability::none);
  CHECK(missing(all, VehicleCapability::backup_model) == VehicleCapability::none);
}

TEST_CASE("each barrier names the capability it needs", "[barriers][registry]") {
  for (BarrierKind kind : kBarrierKinds) {
    INFO(to_string(kind));
    const VehicleCapability need = needs_of(kind);
    switch (kind) {
      case BarrierKind::stopping_distance: CHECK(need == VehicleCapability::braking_deceleration); break;
      case BarrierKind::backup_set: CHECK(need == VehicleCapability::backup_model); break;
      case BarrierKind::covariance: CHECK(need == VehicleCapability::covariance_model); break;
      case BarrierKind::bearing_rate: CHECK(need == VehicleCapability::none); break;
      // The team's barriers are asked ahead, as bearing_rate: any input reaches them.
      case BarrierKind::separation:
      case BarrierKind::team_information:
        CHECK(need == VehicleCapability::none);
        CHECK(needs_team(kind));
        break;
      default: CHECK(need == VehicleCapability::acceleration_input);
    }
  }
}

TEST_CASE("the registry's answers follow the enabled barriers in list order", "[barriers][registry]") {
  BarrierParams b;  // det_op alone: the paper's filter
  CHECK(enabled_barriers(b) == std::vector<BarrierKind>{BarrierKind::det_op});
  CHECK(any_enabled(b));
  set_enabled(b, BarrierKind::det_op, false);
  CHECK_FALSE(any_enabled(b));
  CHECK(enabled_barriers(b).empty());

  // Enabled out of order, listed in the registry's order.
  set_enabled(b, BarrierKind::max_range, true);
  set_enabled(b, BarrierKind::separation, true);
  set_enabled(b, BarrierKind::min_range, true);
  CHECK(enabled_barriers(b) ==
        std::vector<BarrierKind>{BarrierKind::min_range, BarrierKind::max_range, BarrierKind::separation});
  CHECK(enabled_team_barriers(b) == std::vector<BarrierKind>{BarrierKind::separation});

  // The safety barriers' bounds: min_range from below, max_range from above, at their defaults.
  const std::vector<DistanceBound> bounds = enabled_distance_bounds(b);
  REQUIRE(bounds.size() == 2);
  CHECK(bounds[0].kind == BarrierKind::min_range);
  CHECK(bounds[0].bound == RangeBound::lower);
  CHECK(bounds[1].kind == BarrierKind::max_range);
  CHECK(bounds[1].bound == RangeBound::upper);
  CHECK(bounds[1].distance > bounds[0].distance);
  for (const BarrierKind kind : kBarrierKinds) CHECK(is_safety(kind) == (range_bound_of(kind) != RangeBound::none));

  // Only the backup set declares a loop of its own.
  CHECK(enabled_barrier_loops(b).empty());
  set_enabled(b, BarrierKind::backup_set, true);
  const std::vector<BarrierLoop> loops = enabled_barrier_loops(b);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].kind == BarrierKind::backup_set);
  CHECK(loops[0].work_per_sample > 0.0);
}
