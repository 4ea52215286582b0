// The glider's claim G3 and the estimation ranking reported beside it, on made-up cases: G3 is
// the tracking half alone (the paper's own Table II has SC's mean estimation error below SN's),
// and the estimation half is evaluated under its own name.

#include <catch2/catch.hpp>
#include <string>

#include "obs_track/report/paper_claims.hpp"

using namespace obs_track;

namespace {

RunMetrics errors(double track_mean, double est_mean) {
  RunMetrics m;
  m.track_err_mean_m = track_mean;
  m.est_err_mean_m = est_mean;
  return m;
}

bool holds(const std::string& id, const TableCases& c) {
  for (const Claim& claim : table2_claims())
    if (claim.id == id) return claim.holds(c);
  FAIL("no glider claim " << id);
  return false;
}

}  // namespace

TEST_CASE("glider claims: G1-G3, then the estimation ranking under its own name", "[claims]") {
  std::string ids;
  for (const Claim& c : table2_claims()) ids += std::string(c.id) + " ";
  CHECK(ids == "G1 G2 G3 G3-est ");
}

TEST_CASE("G3 is SN's mean tracking error alone, G3-est the estimation ranking", "[claims]") {
  // The paper's Table II means: SN 1.96/0.14, ON 6.81/9.94, SC 2.98/0.13, OC 2.96/0.15 m
  // (tracking/estimation): G3 holds, the estimation ranking does not.
  const TableCases paper{errors(1.9622, 0.14), errors(6.8107, 9.94), errors(2.9828, 0.13), errors(2.9577, 0.15)};
  CHECK(holds("G3", paper));
  CHECK_FALSE(holds("G3-est", paper));

  // SN lowest on both: both hold.
  TableCases both = paper;
  both.sc.est_err_mean_m = 0.2;
  CHECK(holds("G3", both));
  CHECK(holds("G3-est", both));

  // OC tracks best: G3 fails whatever the estimation errors.
  TableCases oc_best = both;
  oc_best.oc.track_err_mean_m = 1.5;
  CHECK_FALSE(holds("G3", oc_best));
  CHECK(holds("G3-est", oc_best));

  // A tie is not "lowest".
  TableCases tie = both;
  tie.on.track_err_mean_m = tie.sn.track_err_mean_m;
  CHECK_FALSE(holds("G3", tie));
}
