// The claims a table of the AUV's four cases checks (scenarios/auv/): A1-A5 are the unicycle's
// C1-C5 carried to a vehicle the paper does not fly. The AUV is a unicycle with a depth channel,
// so the paper's Table I argument applies to its horizontal motion unchanged
// (docs/model/claims.md).

#include "obs_track/vehicles/auv/auv_part.hpp"
#include "obs_track/report/paper_claims.hpp"

namespace obs_track {

const std::vector<Claim>& AuvPart::table_claims() {
  static const std::vector<Claim> claims{{
      {"A1", table1_checks::kOnFails, table1_checks::on_fails},
      {"A2", table1_checks::kOcLikeSc, table1_checks::oc_like_sc},
      {"A3", table1_checks::kScoreOrder, table1_checks::score_order},
      {"A4", table1_checks::kSnTracksBest, table1_checks::sn_tracks_best},
      {"A5", table1_checks::kOcEstimatesAsSn, table1_checks::oc_estimates_as_sn},
  }};
  return claims;
}

}  // namespace obs_track
