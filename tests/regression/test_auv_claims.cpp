// The AUV's Table-I-style cases (scenarios/auv/) against the unicycle's claims carried to it
// (A1-A5, report/paper_claims.hpp), over seeds 1-20; the rates over seeds 1-100 are in
// docs/results/auv.md.
#include <catch2/catch.hpp>

#include "obs_track/report/paper_claims.hpp"
#include "regression_support.hpp"

using namespace obs_track;

TEST_CASE("AUV: the Table-I claims carried to it hold at their rates over 20 seeds", "[regression][auv][claims]") {
  const std::vector<TableCases> cases = test::monte_carlo("scenarios/auv", 20);
  for (const TableCases& c : cases) {
    // Per seed, under state feedback: the barrier raises the observability score well above the
    // tracker's without it, and keeps the tracking error within its initial value. (Under output
    // feedback the barrier does not always hold the estimate: on some seeds OC loses the target,
    // its score falls below SN's; A2 and A3 count those.)
    REQUIRE(c.sc.obs_score_s > 2.0 * c.sn.obs_score_s);
    REQUIRE(c.sc.track_err_max_m <= 1.05 * std::sqrt(10.0));
  }
  auto passed = test::pass_counts(cases, table_claims(VehicleKind::auv));
  INFO("A1 " << passed["A1"] << " A2 " << passed["A2"] << " A3 " << passed["A3"] << " A4 " << passed["A4"]
             << " A5 " << passed["A5"] << " of " << cases.size());
  // Over seeds 1-100: A1 46, A2 70, A3 55, A4 100, A5 80. Floors at about the 5th percentile of
  // 20 draws at those rates.
  CHECK(passed["A1"] >= 5);   // 46 %: the 1 m depth offset keeps the range off zero, so ON runs away less often
  CHECK(passed["A2"] >= 10);  // 70 %
  CHECK(passed["A3"] >= 7);   // 55 %
  CHECK(passed["A4"] == 20);  // 100 %
  CHECK(passed["A5"] >= 12);  // 80 %
}
