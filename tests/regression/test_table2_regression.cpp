// Regression test of paper Table II (gliding robotic fish).
//
// 1. Golden numbers for seed 1 (tests/golden/table2_seed1.csv, written by `obs_track table
//    scenarios/paper/table2/{state_nocbf,output_nocbf,state_cbf,output_cbf}.yaml --seeds 1
//    -o tests/golden/table2_seed1.csv`), relative tolerance 1e-6.
// 2. The claims G1-G3 (docs/model/claims.md) over seeds 1-10, as pass rates. Observed when this was
//    written: G1 0/10, G2 9/10, G3 0/10 (seeds 1-100: G1 0, G2 75, G3 0; G3 is the tracking
//    half alone since the runaway setting was split off, and on seeds 1-100 output feedback tracks slightly better than
//    state feedback, mean 1.27 m against 1.31 m, so it still fails). The independent
//    implementation (docs/model/settings.md, "Reference values") found G1 0/10, G2 8/10, G3 0/10 with these defaults.
//    G1 and G3 fail by the physics of the glider, not by a bug: a glider cannot stop on the
//    target, each pass overshoots and swings the line of sight by about 180 deg, and with
//    accurate velocity measurements the range-only EKF converges within one pass, so output
//    feedback without the barrier does not run away (G1), and tracks as well as state feedback
//    (so SN is not the best, G3). The test pins that finding, and what does hold: the barrier
//    raises the observability score, and output feedback with it behaves like state feedback.

#include "regression_support.hpp"

using namespace obs_track;

TEST_CASE("Table II seed 1 matches the golden numbers", "[regression][table2]") { test::check_seed1_golden("table2"); }

TEST_CASE("Table II claims over 10 seeds", "[regression][table2][claims]") {
  const std::vector<TableCases> cases = test::monte_carlo("table2", 10);
  int score_raised = 0;
  for (const TableCases& c : cases) {
    // No runaway: every case stays within a few metres of the target (max tracking error
    // starts at sqrt(10) m, the initial offset).
    for (const RunMetrics* m : {&c.sn, &c.on, &c.sc, &c.oc}) REQUIRE(m->track_err_max_m < 8.0);
    REQUIRE(c.on.est_err_max_m < 2.0);
    // The barrier raises the observability score with either feedback.
    score_raised += c.sc.obs_score_s > 1.2 * c.sn.obs_score_s && c.oc.obs_score_s > 1.2 * c.on.obs_score_s;
  }
  // Over seeds 1-100 the barrier raises both scores by 1.2x on 75 seeds (main before the barriers
  // were written once) and 77 (after; docs/results/rebaseline-barriers-once.md); seeds 1-10 gave 9
  // and 8. At a rate of 75 %, 6 of 10 or more has probability 0.92.
  CHECK(score_raised >= 6);
  auto passed = test::pass_counts(cases, table2_claims());
  INFO("G1 " << passed["G1"] << " G2 " << passed["G2"] << " G3 " << passed["G3"] << " of " << cases.size());
  CHECK(passed["G2"] >= 7);  // observed 9/10
  CHECK(passed["G1"] <= 2);  // observed 0/10: no runaway without the barrier (see above)
  CHECK(passed["G3"] <= 2);  // observed 0/10 (the tracking half alone)
}
