// The ROV's Table-I-style cases (scenarios/rov/) against the unicycle's claims carried to it
// (R1-R5, report/paper_claims.hpp), over seeds 1-20; the rates over seeds 1-100 are in
// docs/results/rov.md.
#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/report/paper_claims.hpp"
#include "regression_support.hpp"

using namespace obs_track;

TEST_CASE("ROV: the Table-I claims carried to it hold at their rates over 20 seeds", "[regression][rov][claims]") {
  const std::vector<TableCases> cases = test::monte_carlo("scenarios/rov", 20);
  for (const TableCases& c : cases) {
    // Per seed, under state feedback: the barrier raises the observability score well above the
    // tracker's without it, and keeps the tracking error within its initial value; under output
    // feedback with the barrier the estimate stays within 2 m of the truth (its largest error
    // over seeds 1-100 is 1.63 m; without the barrier, 4 m to 440 m).
    REQUIRE(c.sc.obs_score_s > 5.0 * c.sn.obs_score_s);
    REQUIRE(c.sc.track_err_max_m <= 1.05 * std::sqrt(10.0));
    REQUIRE(c.oc.est_err_max_m < 2.0);
  }
  auto passed = test::pass_counts(cases, table_claims(VehicleKind::rov));
  INFO("R1 " << passed["R1"] << " R2 " << passed["R2"] << " R3 " << passed["R3"] << " R4 " << passed["R4"]
             << " R5 " << passed["R5"] << " of " << cases.size());
  // Over seeds 1-100: R1 74, R2 98, R3 73, R4 100, R5 90 (seeds 1-20: 17, 20, 16, 20, 18).
  // Floors at about the 5th percentile of 20 draws at those rates.
  CHECK(passed["R1"] >= 11);  // 74 %: on the others the estimate converges before the ROV is on top of the target
  CHECK(passed["R2"] >= 18);  // 98 %
  CHECK(passed["R3"] >= 11);  // 73 %
  CHECK(passed["R4"] == 20);  // 100 %
  CHECK(passed["R5"] >= 15);  // 90 %
}
