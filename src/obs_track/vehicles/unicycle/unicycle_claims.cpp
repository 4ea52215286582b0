// The claims a table of the unicycle's four cases checks: the paper's Table I's claims C1-C5 (report/paper_claims.cpp).

#include "obs_track/report/paper_claims.hpp"
#include "obs_track/vehicles/unicycle/unicycle_part.hpp"

namespace obs_track {

const std::vector<Claim>& UnicyclePart::table_claims() { return table1_claims(); }

}  // namespace obs_track
