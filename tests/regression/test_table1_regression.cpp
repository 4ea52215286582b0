// Regression test of paper Table I (unicycle).
//
// 1. Golden numbers: every summary metric of the four cases for seed 1 against the values this
//    code produced when the golden file was made (tests/golden/table1_seed1.csv, written by
//    `obs_track table scenarios/paper/table1/{state_nocbf,output_nocbf,state_cbf,output_cbf}.yaml
//    --seeds 1 -o tests/golden/table1_seed1.csv`). Tolerance: relative 1e-6 (absolute 1e-9
//    near zero). The run is deterministic, so on one build the numbers agree to the last bit;
//    the tolerance only admits other compilers' rounding of libm.
// 2. The paper's qualitative claims C1-C4 (docs/model/claims.md) on a Monte Carlo of 40 seeds,
//    asserted as pass rates with floors. Per seed they cannot all hold: C1 and C3 fail together
//    on the seeds where the estimate converges before the tracker reaches the target, so no
//    runaway starts (about a fifth of the seeds, by the physics of docs/model/settings.md,
//    "Why these values").
//    Observed when the floors were set (seeds 1-40): C1 31/40, C2 36/40, C3 31/40, C4 40/40.
//    Seeds 1-100: C1 75, C2 89, C3 75, C4 100 (independent implementation: 79, 92, 79, 100;
//    docs/model/settings.md, "Reference values").

#include "regression_support.hpp"

using namespace obs_track;

TEST_CASE("Table I seed 1 matches the golden numbers", "[regression][table1]") { test::check_seed1_golden("table1"); }

TEST_CASE("Table I claims hold at the stated rates over 40 seeds", "[regression][table1][claims]") {
  const std::vector<TableCases> cases = test::monte_carlo("table1", 40);
  for (const TableCases& c : cases) {
    // Per seed, what must always hold: the barrier keeps OC's tracking bounded and its
    // observability well above SN's (CBF raises the score).
    REQUIRE(c.oc.track_err_max_m <= 1.05 * std::sqrt(10.0));
    REQUIRE(c.oc.obs_score_s > 2.0 * c.sn.obs_score_s);
    REQUIRE(c.sc.obs_score_s > 2.0 * c.sn.obs_score_s);
  }
  auto passed = test::pass_counts(cases, table1_claims());
  INFO("C1 " << passed["C1"] << " C2 " << passed["C2"] << " C3 " << passed["C3"] << " C4 " << passed["C4"]
             << " C5 " << passed["C5"] << " of " << cases.size());
  // Floors: a little below the observed rates (31, 36, 31, 40 of 40), far above chance.
  CHECK(passed["C1"] >= 26);  // 65 %
  CHECK(passed["C2"] >= 32);  // 80 %
  CHECK(passed["C3"] >= 26);  // 65 %
  CHECK(passed["C4"] >= 38);  // 95 %
  // C5 fails on (nearly) every seed with a physical range sensor; see docs/model/claims.md.
  CHECK(passed["C5"] <= 4);
}
