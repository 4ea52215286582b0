// Regression of the barrier studies (scenarios/studies/barriers/, README "Beyond the
// paper"):
// 1. Golden numbers for seed 1 of every study scenario, unicycle and glider
//    (tests/golden/barriers_seed1.csv, written by `obs_track table <the 21 files> --seeds 1
//    -o tests/golden/barriers_seed1.csv` from the repository root), relative tolerance 1e-6.
// 2. The README's readings as assertions, over seeds 1-5.

#include <string>
#include <vector>

#include "regression_support.hpp"

using namespace obs_track;

namespace {

const std::string kStudy = "scenarios/studies/barriers/";

const std::vector<std::string> kStudyFiles = {
    "det_op", "det_op_min_range", "det_op_margin", "det_op_margin_min_range", "inverse_condition",
    "inverse_condition_min_range", "covariance", "covariance_min_range", "covariance_soft_min_range", "min_range",
    "glider_det_op_margin", "glider_none", "glider_det_op", "glider_det_op_min_range", "glider_inverse_condition",
    "glider_inverse_condition_min_range", "glider_inverse_condition_high", "glider_covariance",
    "glider_covariance_min_range", "glider_covariance_soft_min_range", "glider_min_range"};

// The metrics of the given study scenarios over seeds 1..seeds: result[file][seed - 1].
std::map<std::string, std::vector<RunMetrics>> study(const std::vector<std::string>& files, int seeds) {
  std::vector<Scenario> runs;
  for (const std::string& f : files) {
    const Scenario base = io::load_scenario(test::source_path(kStudy + f + ".yaml"));
    for (int s = 1; s <= seeds; ++s) {
      runs.push_back(base);
      runs.back().noise.seed = static_cast<std::uint64_t>(s);
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  std::map<std::string, std::vector<RunMetrics>> result;
  for (std::size_t i = 0; i < out.size(); ++i) {
    INFO(runs[i].name << " seed " << runs[i].noise.seed << ": " << out[i].error);
    REQUIRE(out[i].metrics.has_value());
    result[files[i / static_cast<std::size_t>(seeds)]].push_back(*out[i].metrics);
  }
  return result;
}

double mean(const std::vector<RunMetrics>& runs, double RunMetrics::*member) {
  double sum = 0.0;
  for (const RunMetrics& m : runs) sum += m.*member;
  return sum / static_cast<double>(runs.size());
}

}  // namespace

TEST_CASE("barrier studies: seed 1 matches the golden numbers", "[regression][barriers]") {
  std::vector<std::string> paths;
  for (const std::string& f : kStudyFiles) paths.push_back(kStudy + f + ".yaml");
  test::check_golden("tests/golden/barriers_seed1.csv", paths);
}

TEST_CASE("barrier studies: the README's readings over 5 seeds", "[regression][barriers]") {
  const int seeds = 5;
  auto r = study({"det_op", "det_op_min_range", "glider_none", "glider_det_op", "glider_inverse_condition",
                  "glider_inverse_condition_high", "glider_min_range"},
                 seeds);
  // Unicycle: min_range lifts the closest approach from about 1.5 cm to about 0.34 m, and
  // doubles the mean tracking error (the orbit's floor).
  CHECK(mean(r["det_op"], &RunMetrics::range_min_m) < 0.05);
  CHECK(mean(r["det_op_min_range"], &RunMetrics::range_min_m) > 0.3);
  CHECK(mean(r["det_op_min_range"], &RunMetrics::track_err_mean_m) >
        1.5 * mean(r["det_op"], &RunMetrics::track_err_mean_m));
  for (int s = 0; s < seeds; ++s) {
    INFO("seed " << s + 1);
    // Glider: the paper's barrier raises both observability scores on every seed ...
    CHECK(r["glider_det_op"][s].obs_score_s > r["glider_none"][s].obs_score_s);
    CHECK(r["glider_det_op"][s].obs_score_gramian_s > r["glider_none"][s].obs_score_gramian_s);
    // ... and never leaves its set.
    CHECK(r["glider_det_op"][s].barrier(BarrierKind::det_op).left_set_steps == 0);
    // min_range alone keeps the true 3D distance (0.8 m) under output feedback.
    CHECK(r["glider_min_range"][s].range_min_m >= 0.8);
    CHECK(r["glider_min_range"][s].barrier(BarrierKind::min_range).left_set_steps == 0);
    // inverse_condition at the unicycle's 0.1 is infeasible almost throughout and the glider
    // ends on a wide orbit.
    CHECK(r["glider_inverse_condition_high"][s].filter_infeasible_steps > 1000);
    CHECK(r["glider_inverse_condition_high"][s].track_err_mean_m > 5.0);
  }
  // inverse_condition at 0.02 estimates better than det_op, and tracks worse.
  CHECK(mean(r["glider_inverse_condition"], &RunMetrics::est_err_mean_m) <
        mean(r["glider_det_op"], &RunMetrics::est_err_mean_m));
  CHECK(mean(r["glider_inverse_condition"], &RunMetrics::track_err_mean_m) >
        mean(r["glider_det_op"], &RunMetrics::track_err_mean_m));
}
