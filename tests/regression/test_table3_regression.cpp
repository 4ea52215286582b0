// Regression of Table III (paper Section IV-E): the observability-optimising MPC against the
// CBF, for the unicycle and the glider, all under output feedback.
//  - Golden numbers for seed 1 of all four columns (tests/golden/table3_seed1.csv, written by
//    `obs_track table scenarios/paper/table3/{unicycle_optimize,unicycle_cbf,glider_optimize,glider_cbf}.yaml
//    --seeds 1 -o tests/golden/table3_seed1.csv`), relative tolerance 1e-6.
//  - The paper's claims T1 and T2 (docs/model/claims.md), asserted per seed on the metrics where they
//    hold on (nearly) every seed of the Monte Carlo in the README: unicycle mean estimation error
//    and score; glider max and mean tracking error and score. Where they do not hold on most
//    seeds, what does hold is asserted: the unicycle's max tracking error is the CBF's start,
//    sqrt(10) m, and the MPC's that or more (the claim holds on 19 of 100 seeds); the glider's
//    mean estimation error is asserted to fail (the MPC circles wide, where range is
//    informative), so a change in either direction shows here.
//  - T3: the CBF's controller is cheaper per step than the MPC's (measured on the same runs,
//    a ratio far from 1 on any machine: about 0.01 in the README; asserted < 0.5).

#include <catch2/catch.hpp>

#include <cmath>

#include "regression_support.hpp"

using namespace obs_track;

namespace {

const std::string kDir = "scenarios/paper/table3/";

struct ComparisonRuns {
  std::vector<RunMetrics> optimize, cbf;
};

ComparisonRuns run_pair(const std::string& vehicle, std::uint64_t first_seed, std::uint64_t last_seed) {
  const Scenario mpc = io::load_scenario(test::source_path(kDir + vehicle + "_optimize.yaml"));
  const Scenario cbf = io::load_scenario(test::source_path(kDir + vehicle + "_cbf.yaml"));
  std::vector<Scenario> runs;
  for (std::uint64_t seed = first_seed; seed <= last_seed; ++seed) {
    for (const Scenario* s : {&mpc, &cbf}) {
      runs.push_back(*s);
      runs.back().noise.seed = seed;
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  ComparisonRuns r;
  for (std::size_t k = 0; k < out.size(); k += 2) {
    REQUIRE(out[k].metrics.has_value());
    REQUIRE(out[k + 1].metrics.has_value());
    r.optimize.push_back(*out[k].metrics);
    r.cbf.push_back(*out[k + 1].metrics);
  }
  return r;
}

}  // namespace

TEST_CASE("Table III seed 1 matches the golden numbers", "[regression][table3]") {
  test::check_golden("tests/golden/table3_seed1.csv",
                     {kDir + "unicycle_optimize.yaml", kDir + "unicycle_cbf.yaml", kDir + "glider_optimize.yaml",
                      kDir + "glider_cbf.yaml"});
}

TEST_CASE("Table III unicycle: the CBF's advantage (T1) and its cost (T3)", "[regression][table3]") {
  const ComparisonRuns r = run_pair("unicycle", 2, 4);
  for (std::size_t k = 0; k < r.cbf.size(); ++k) {
    INFO("seed " << k + 2);
    const RunMetrics& o = r.optimize[k];
    const RunMetrics& c = r.cbf[k];
    CHECK(c.obs_score_s > o.obs_score_s);
    CHECK(c.est_err_mean_m < o.est_err_mean_m);
    // Both start sqrt(10) m from the target: the CBF's largest tracking error is that start, the
    // MPC's the start or more (the paper's 4.20 m against 3.16 m; here on some seeds, seed 2 among them).
    CHECK(c.track_err_max_m == Approx(std::sqrt(10.0)).epsilon(1e-9));
    CHECK(o.track_err_max_m >= c.track_err_max_m - 1e-9);
    CHECK(c.controller_time_s < 0.5 * o.controller_time_s);
    CHECK(o.nominal_solver_failures == 0);
    CHECK(o.nominal_evaluations_mean >= 1);
  }
}

TEST_CASE("Table III glider: the CBF's advantage (T2) and its cost (T3)", "[regression][table3][glider]") {
  const ComparisonRuns r = run_pair("glider", 2, 3);
  for (std::size_t k = 0; k < r.cbf.size(); ++k) {
    INFO("seed " << k + 2);
    const RunMetrics& o = r.optimize[k];
    const RunMetrics& c = r.cbf[k];
    CHECK(c.track_err_max_m < o.track_err_max_m);
    CHECK(c.track_err_mean_m < o.track_err_mean_m);
    CHECK(c.obs_score_s > o.obs_score_s);
    CHECK_FALSE(c.est_err_mean_m < o.est_err_mean_m);
    CHECK(c.controller_time_s < 0.5 * o.controller_time_s);
    CHECK(o.nominal_solver_failures == 0);
  }
}
