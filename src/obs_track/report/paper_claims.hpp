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
const std::vector<Claim>& table1_claims();
// G1-G3 for the glider (Table II), in order, then G3-est: the estimation ranking that is
// reported beside G3 but is not one of the paper's claims.
const std::vector<Claim>& table2_claims();
// The claims a table of the four cases checks, by vehicle: its part's (Part::table_claims).
const std::vector<Claim>& table_claims(VehicleKind vehicle);

// The checks of C1-C5, for a vehicle that carries Table I's claims to its own table under its
// own ids (the AUV's A1-A5, vehicles/auv/auv_claims.cpp), with their statements.
namespace table1_checks {
inline constexpr const char* kOnFails =
    "ON fails: mean tracking and estimation errors >= 3x every other case, max estimation error >= sqrt(10) m";
inline constexpr const char* kOcLikeSc =
    "OC behaves like SC: mean errors within 1.5x of SC's, max tracking error <= 1.05 sqrt(10) m";
inline constexpr const char* kScoreOrder = "observability score: min(SC, OC) > SN > ON";
inline constexpr const char* kSnTracksBest = "SN has the lowest mean tracking error";
inline constexpr const char* kOcEstimatesAsSn = "OC's mean estimation error <= SN's";
bool on_fails(const TableCases& c);
bool oc_like_sc(const TableCases& c);
bool score_order(const TableCases& c);
bool sn_tracks_best(const TableCases& c);
bool oc_estimates_as_sn(const TableCases& c);
}  // namespace table1_checks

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
