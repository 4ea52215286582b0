// The claims a table of the glider's four cases checks: the paper's Table II's claims G1-G3 (report/paper_claims.cpp).

#include "obs_track/report/paper_claims.hpp"
#include "obs_track/vehicles/glider/glider_part.hpp"

namespace obs_track {

const std::vector<Claim>& GliderPart::table_claims() { return table2_claims(); }

}  // namespace obs_track
