// The barriers in the closed loop : min_range holds at every sample of
// every run on the filter's state, beside each observability barrier; with state feedback
// that state is the truth, so the minimum distance to the target is at least d_min.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/control/barriers/min_range_barrier_params.hpp"
#include "obs_track/control/barriers/covariance_barrier_params.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier_params.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "min_range_study_runs.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("min_range holds at every sample beside each observability barrier", "[barriers][closed_loop]") {
  std::vector<Scenario> runs;
  // With covariance_min_range too: its hard covariance barrier starts violated and infeasible,
  // and the fallback (observability relaxed, min_range hard) must still keep min_range.
  for (const char* stem : {"det_op_min_range", "det_op_margin_min_range", "inverse_condition_min_range",
                           "covariance_min_range", "covariance_soft_min_range", "min_range"}) {
    const Scenario base = io::load_scenario(test::source_path(std::string("scenarios/studies/barriers/") + stem + ".yaml"));
    for (FeedbackKind feedback : {FeedbackKind::state, FeedbackKind::output}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        runs.push_back(base);
        runs.back().feedback = feedback;
        runs.back().noise.seed = seed;
      }
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].name << " feedback " << to_string(runs[i].feedback) << " seed " << runs[i].noise.seed);
    REQUIRE(out[i].metrics.has_value());
    const RunMetrics& m = *out[i].metrics;
    CHECK(m.barrier(BarrierKind::min_range).violated_steps == 0);
    CHECK(m.barrier(BarrierKind::min_range).left_set_steps == 0);
    CHECK(m.barrier(BarrierKind::min_range).min >= 0.0);
    if (runs[i].feedback == FeedbackKind::state) CHECK(m.track_err_min_m >= runs[i].cbf.barriers.of<MinRangeBarrierParams>().distance);
    // A soft barrier that starts violated reports the slack it used.
    if (runs[i].cbf.barriers.of<CovarianceBarrierParams>().enabled && runs[i].cbf.barriers.of<CovarianceBarrierParams>().soft)
      CHECK(m.barrier(BarrierKind::covariance).slack_max > 0.0);
  }
}

TEST_CASE("the paper's barrier never leaves its set, and reports a column per barrier", "[barriers][closed_loop]") {
  Scenario sc = io::load_scenario(test::source_path("scenarios/studies/barriers/det_op_min_range.yaml"));
  const RunRecord record = run_closed_loop(sc);
  REQUIRE(record.labels.barrier_names == std::vector<std::string>{"det_op", "min_range"});
  for (const SampleRecord& s : record.samples) REQUIRE(s.barriers.size() == 2);
  const RunMetrics m = compute_metrics(record);
  CHECK(m.barrier(BarrierKind::det_op).violated_steps == 0);
  CHECK(std::isnan(m.barrier(BarrierKind::inverse_condition).min));
  CHECK(std::isnan(m.barrier(BarrierKind::covariance).violated_steps));
  CHECK(m.obs_score_gramian_s > 0.0);
  CHECK(m.ekf_pos_var_max_integral_m2s > 0.0);
}

TEST_CASE("glider: min_range holds at every feasible sample beside each observability barrier",
          "[barriers][closed_loop][glider]") {
  // The glider study's rows with min_range (0.8 m in 3D, the target at 3 m depth inside the
  // glide band), under state and output feedback.
  std::vector<Scenario> runs;
  for (const char* stem : {"glider_det_op_min_range", "glider_inverse_condition_min_range",
                           "glider_covariance_soft_min_range", "glider_min_range"}) {
    const Scenario base = io::load_scenario(test::source_path(std::string("scenarios/studies/barriers/") + stem + ".yaml"));
    for (FeedbackKind feedback : {FeedbackKind::state, FeedbackKind::output}) {
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        runs.push_back(base);
        runs.back().feedback = feedback;
        runs.back().noise.seed = seed;
      }
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  int always_met = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].name << " feedback " << to_string(runs[i].feedback) << " seed " << runs[i].noise.seed);
    REQUIRE(out[i].metrics.has_value());
    const RunMetrics& m = *out[i].metrics;
    // Forward invariance: h never turns negative after a sample inside the set where
    // min_range's condition was met. Where the filter had to give min_range up (the glider
    // cannot always brake: unmet steps), h may dip and then return.
    CHECK(m.barrier(BarrierKind::min_range).left_set_steps == 0);
    const double d = runs[i].cbf.barriers.of<MinRangeBarrierParams>().distance;
    if (m.barrier(BarrierKind::min_range).unmet_steps == 0) {
      ++always_met;
      CHECK(m.barrier(BarrierKind::min_range).violated_steps == 0);
      CHECK(m.barrier(BarrierKind::min_range).min >= 0.0);
      // On the truth: with state feedback the filter's position is the true one (the depth is
      // measured with 1 cm noise, well inside the 3 cm buffer).
      if (runs[i].feedback == FeedbackKind::state) CHECK(m.range_min_m >= d);
    }
    if (runs[i].cbf.barriers.of<CovarianceBarrierParams>().enabled && runs[i].feedback == FeedbackKind::output)
      CHECK(m.barrier(BarrierKind::covariance).slack_max > 0.0);
  }
  // The runs where min_range's condition could be met throughout (11 of these 16 when written)
  // are the ones that test the guarantee: they must not be rare.
  CHECK(always_met >= 8);
}

TEST_CASE("stopping_distance: under state feedback the true distance never falls below the bound",
          "[barriers][closed_loop][stopping_distance]") {
  // The unicycle and the AUV of the input-aware study (beside det_op): the condition is met at
  // every sample, h stays >= 0 on the true state and the true range at or above d_min.
  const auto [runs, out] = test::min_range_study_runs({"unicycle_stopping_state", "auv_stopping_state"}, 3);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].name << " seed " << runs[i].noise.seed);
    REQUIRE(out[i].metrics.has_value());
    const RunMetrics& m = *out[i].metrics;
    CHECK(m.barrier(BarrierKind::stopping_distance).unmet_steps == 0);
    // On the truth, not on the filter's state: under state feedback that state still has the
    // measured depth (the AUV's, 2 cm noise), heading and speed, and h charges the closing speed.
    CHECK(m.safety_true_negative_steps == 0);
    CHECK(m.range_below_bound_steps == 0);
    CHECK(m.range_min_m >= runs[i].cbf.barriers.of<StoppingDistanceBarrierParams>().distance);
    CHECK(std::isnan(m.barrier(BarrierKind::min_range).min));
  }
}
