// The barrier registry's capability check (control/barriers/barrier_registry.hpp): which enabled
// barriers a vehicle without a capability cannot take. Every bundled vehicle has every
// capability, so this is where a vehicle that lacks one is exercised: with no capability, the
// three barriers that need one are refused, in list order, and only while enabled.

#include <catch2/catch.hpp>

#include <algorithm>

#include "obs_track/control/barriers/barrier_registry.hpp"

using namespace obs_track;

TEST_CASE("a vehicle without a capability refuses exactly the enabled barriers that need it", "[barriers][registry]") {
  BarrierParams b;
  b.of<DetOpBarrierPart>().enabled = true;
  b.of<StoppingDistanceBarrierPart>().enabled = true;
  b.of<BackupSetBarrierPart>().enabled = true;
  b.of<CovarianceBarrierPart>().enabled = true;
  b.of<MinRangeBarrierPart>().enabled = true;

  const VehicleCapabilities none{};
  CHECK(unsupported_barriers(none, b) ==
        std::vector<BarrierKind>{BarrierKind::covariance, BarrierKind::stopping_distance, BarrierKind::backup_set});

  VehicleCapabilities no_backup{.braking_deceleration = true, .backup_model = false, .covariance_model = true};
  CHECK(unsupported_barriers(no_backup, b) == std::vector<BarrierKind>{BarrierKind::backup_set});
  b.of<BackupSetBarrierPart>().enabled = false;  // a barrier left off needs nothing
  CHECK(unsupported_barriers(no_backup, b).empty());

  const VehicleCapabilities all{.braking_deceleration = true, .backup_model = true, .covariance_model = true};
  b.of<BackupSetBarrierPart>().enabled = true;
  CHECK(unsupported_barriers(all, b).empty());

  // A vehicle commanded in velocity takes only the barriers that need no acceleration input.
  VehicleCapabilities velocity = all;
  velocity.acceleration_input = false;
  b.of<DetOpBarrierPart>().enabled = true;
  b.of<MinRangeBarrierPart>().enabled = true;
  b.of<BearingRatePart>().enabled = true;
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
    const VehicleCapability need = visit_barrier(kind, []<class Part>(Part) { return Part::needs; });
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
