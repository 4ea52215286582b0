// The keys of the target problem and the ranging schedule: defaults, and the located refusals of
// what does not fit together.

#include <catch2/catch.hpp>

#include <string>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "scenario_refusal.hpp"

using namespace obs_track;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string refusal(const std::string& text) { return test::scenario_refusal(text, "s.yaml"); }

const std::string kTracker = "schema_version: 1\nvehicle:\n  type: speed_unicycle\n";

}  // namespace

TEST_CASE("estimation.unknown: target picks the target's estimator; the default stays the paper's", "[io][localization]") {
  const Scenario paper = io::load_scenario_text("schema_version: 1\n", "s.yaml");
  CHECK(paper.unknown == EstimationUnknown::tracker);
  CHECK(paper.estimator == EstimatorKind::ekf);
  CHECK(paper.ranging.period == 0.0);
  const Scenario target = io::load_scenario_text(kTracker + "estimation:\n  unknown: target\n", "s.yaml");
  CHECK(target.estimator == EstimatorKind::target_cv);
  CHECK(target.nominal == NominalKind::pursuit_circle);
  // Every vehicle has the target's estimator.
  CHECK(io::load_scenario_text("schema_version: 1\nestimation:\n  unknown: target\n", "s.yaml").estimator ==
        EstimatorKind::target_cv);
}

TEST_CASE("what does not fit the target problem or the ranging schedule is a located refusal", "[io][localization]") {
  CHECK_THAT(refusal(kTracker + "estimation:\n  unknown: target\n  estimator: ekf\n"),
             StartsWith("s.yaml:6:14: estimation.estimator: expected an estimator of the target (estimation.unknown: "
                        "target): 'target_cv', 'target_singer', got 'ekf'"));
  CHECK_THAT(refusal(kTracker + "estimation:\n  estimator: target_cv\n"),
             Contains("estimation.estimator: expected an estimator of the tracker"));
  CHECK_THAT(refusal(kTracker + "simulation:\n  dt: 0.1\nranging:\n  period: 0.25\n"),
             StartsWith("s.yaml:7:11: ranging.period: expected a whole multiple of simulation.dt = 0.1"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  first_ping: 0.3\n"),
             Contains("ranging.first_ping: expected a whole multiple of simulation.dt = 0.2"));
  CHECK_THAT(refusal(kTracker + "simulation:\n  duration: 10\nranging:\n  first_ping: 20\n"),
             Contains("ranging.first_ping: expected a time within the run"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  period: -1\n"), Contains("ranging.period"));
  CHECK_THAT(refusal(kTracker + "controller:\n  pursuit_circle:\n    offset: 0\n"),
             Contains("controller.pursuit_circle.offset: expected a nonzero offset"));
  CHECK_THAT(refusal("schema_version: 1\nvehicle:\n  type: speed_unicycle\n  speed_min: 3\n"),
             Contains("vehicle.speed_min: expected a speed at most vehicle.speed_max = 2"));
  // A vehicle commanded in velocity takes no barrier; an estimator of the target has no covariance model.
  CHECK_THAT(refusal(kTracker + "filter:\n  type: cbf\n"),
             Contains("filter.barriers.det_op.enabled: vehicle speed_unicycle has no input that reaches its horizontal "
                      "motion through its acceleration"));
  CHECK_THAT(refusal("schema_version: 1\nestimation:\n  unknown: target\nfilter:\n  type: cbf\n  barriers:\n"
                     "    covariance:\n      enabled: true\n"),
             Contains("filter.barriers.covariance.enabled: estimator target_cv has no estimator covariance model"));
}

TEST_CASE("the ranging link's settings that cannot hold are located refusals", "[io][localization][ranging]") {
  CHECK_THAT(refusal(kTracker + "simulation:\n  duration: 10\nranging:\n  delay: 12\n"),
             Contains("ranging.delay: expected a delay (delay + delay_spread = 12 s) shorter than the run"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  dropout: 1.5\n"), Contains("ranging.dropout"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  outlier: -0.1\n"), Contains("ranging.outlier"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  burst_length: 0.5\n"), Contains("ranging.burst_length"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  period: 2\n  dropout: 0.9\n  dropout_model: bursty\n  burst_length: 2\n"),
             Contains("ranging.burst_length: expected at least dropout / (1 - dropout) = 9 pings"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  period: 2\n  jitter: 1\n"),
             Contains("ranging.jitter: expected less than half of ranging.period = 2 s"));
  CHECK_THAT(refusal(kTracker + "ranging:\n  jitter: 0.2\n"), Contains("ranging.jitter"));
  CHECK_THAT(refusal(kTracker + "estimation:\n  gate_probability: 1\n"), Contains("estimation.gate_probability"));
}

TEST_CASE("target_link is for the paper's problem: with the target unknown it is refused", "[io][localization][target_link]") {
  CHECK_THAT(refusal(kTracker + "estimation:\n  unknown: target\ntarget_link:\n  period: 2\n"),
             Contains("target_link.period: expected 0 (no target_link setting): with estimation.unknown: target"));
  CHECK_THAT(refusal("schema_version: 1\ntarget_link:\n  period: 0.3\n"),
             Contains("target_link.period: expected a whole multiple of simulation.dt = 0.2"));
  CHECK_THAT(refusal("schema_version: 1\nsimulation:\n  duration: 10\ntarget_link:\n  delay: 10\n"),
             Contains("target_link.delay: expected a delay"));
}
