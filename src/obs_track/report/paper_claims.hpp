#pragma once
// The paper's qualitative claims about Table I as per-seed checks (SCENARIOS.md §4).
// Cases: SN (state, no CBF), ON (output, no CBF), SC (state, CBF), OC (output, CBF).

#include <array>
#include <string>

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

// C1-C5 for the unicycle, in order.
const std::array<Claim, 5>& unicycle_claims();

}  // namespace obs_track
