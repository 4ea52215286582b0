// Regression test of the target-localization setup's one-tracker case
// (scenarios/localization/one_tracker.yaml, docs/model/target-localization.md).
//
// 1. Golden numbers for seed 1 (tests/golden/localization_seed1.csv, written by `obs_track table
//    scenarios/localization/one_tracker.yaml --seeds 1 -o tests/golden/localization_seed1.csv`;
//    scripts/rebaseline.sh regenerates it with the others), relative tolerance 1e-6.
// 2. The setup's own figure: its authors' code gives seed 1 a mean E_loc over t >= 200 s of about
//    0.6 m; over seeds 1-20 our mean target_err_mean_m must lie within 25 % of it. Measured when
//    written: 0.645 (per seed 0.51 to 0.77), every run converged (final error at most 0.83 m).

#include "regression_support.hpp"

using namespace obs_track;

TEST_CASE("the one-tracker localization case, seed 1, matches the golden numbers", "[regression][localization]") {
  test::check_golden("tests/golden/localization_seed1.csv", {"scenarios/localization/one_tracker.yaml"});
}

TEST_CASE("the one-tracker localization case over 20 seeds is within 25 % of the setup's E_loc", "[regression][localization]") {
  const Scenario base = io::load_scenario(test::source_path("scenarios/localization/one_tracker.yaml"));
  std::vector<Scenario> runs;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    runs.push_back(base);
    runs.back().noise.seed = seed;
  }
  double sum = 0.0;
  for (const BatchOutcome& o : run_batch(runs, 0)) {
    REQUIRE(o.metrics.has_value());
    const RunMetrics& m = *o.metrics;
    sum += m.target_err_mean_m;
    CHECK(m.target_err_final_m < 2.0);   // converged
    CHECK(m.pursuit_err_mean_m < 3.0);   // on the circle about the true target, within metres
    CHECK(m.range_updates == 226);
  }
  const double mean = sum / 20.0;
  INFO("mean target_err_mean_m over seeds 1-20: " << mean);
  CHECK(mean >= 0.75 * 0.6);
  CHECK(mean <= 1.25 * 0.6);
}
