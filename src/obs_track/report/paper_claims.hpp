#pragma once
// The paper's qualitative claims about Tables I and II as per-seed checks (docs/model/claims.md).
// Cases: SN (state, no CBF), ON (output, no CBF), SC (state, CBF), OC (output, CBF).

#include <vector>
#include <string>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/metrics.hpp"

namespace obs_track {

struct TableCases {
  RunMetrics sn, on, sc, oc;
};

struct Claim {
  const char* id;
  const char* statement;
  bool (*holds)(const TableCases&);
};

// C1-C5 for the unicycle (Table I), in order.
const std::vector<Claim>& unicycle_claims();
// G1-G3 for the glider (Table II), in order, then G3-est: the estimation ranking that is
// reported beside G3 but is not one of the paper's claims.
const std::vector<Claim>& glider_claims();
// A1-A5 for the AUV's Table-I-style cases (scenarios/auv/): the unicycle's C1-C5 carried to a
// vehicle the paper does not fly. The AUV is a unicycle with a depth channel, so the paper's
// Table I argument applies to its horizontal motion unchanged (docs/model/claims.md).
const std::vector<Claim>& auv_claims();
// The claims a table of the four cases checks, by vehicle.
const std::vector<Claim>& table_claims(VehicleKind vehicle);

// Table III: the observability-optimising MPC against the CBF, both under output feedback.
struct ComparisonCases {
  RunMetrics optimize, cbf;
};

struct ComparisonClaim {
  const char* id;
  const char* statement;
  bool (*holds)(const ComparisonCases&);
};

// T1 (T2 for the glider) split by metric: the CBF beats the MPC on max and mean estimation
// error, max and mean tracking error, and the score; and all five at once.
const std::vector<ComparisonClaim>& comparison_claims();

}  // namespace obs_track
