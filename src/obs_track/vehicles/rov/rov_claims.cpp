// The claims a table of the ROV's four cases checks (scenarios/rov/): R1-R5 are the unicycle's
// C1-C5 carried to a vehicle the paper does not fly (docs/model/claims.md). The ROV's barrier is
// the paper's det_op on the horizontal O_p, so Table I's argument applies to its horizontal
// motion: driven straight at the target, range alone stops telling it where it is.

#include "obs_track/vehicles/rov/rov_part.hpp"
#include "obs_track/report/paper_claims.hpp"

namespace obs_track {

const std::vector<Claim>& RovPart::table_claims() {
  static const std::vector<Claim> claims{{
      {"R1", table1_checks::kOnFails, table1_checks::on_fails},
      {"R2", table1_checks::kOcLikeSc, table1_checks::oc_like_sc},
      {"R3", table1_checks::kScoreOrder, table1_checks::score_order},
      {"R4", table1_checks::kSnTracksBest, table1_checks::sn_tracks_best},
      {"R5", table1_checks::kOcEstimatesAsSn, table1_checks::oc_estimates_as_sn},
  }};
  return claims;
}

}  // namespace obs_track
