// The backup-set barrier's sampled condition (condition: sampled,
// control/barriers/backup_set_barrier.hpp): the input held for one sample, then the backup
// law. Checked: the backup law's own input meets the exact condition wherever h_b >= 0 (the
// rollout it composes is this sample's rollout continued, what makes the fallback safe); at
// rest, where the continuous condition has no first-order authority under `brake`, the sampled
// one has; the filter applies an input that meets the exact condition wherever h_b >= 0; and in
// the closed loop the true distance stays above the bound.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/control/barriers/backup_set_barrier_params.hpp"
#include "obs_track/control/barriers/backup_set_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "barrier_test_support.hpp"
#include "min_range_study_runs.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

namespace {

BackupSetSettings sampled(double gain, double buffer = 0.0) {
  BackupSetSettings s{0.3, buffer, 0.0, gain, 3.0, 0.1, BackupLaw::brake};
  s.condition = BackupCondition::sampled;
  s.sample = 0.2;
  return s;
}

// Random unicycle and AUV states near a target at constant velocity.
Feedback random_feedback(test::RandomPoints& rng, bool planar) {
  TargetState target{Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15)),
                     Eigen::Vector2d::Zero(), 2.0};
  Eigen::VectorXd state(planar ? 4 : 5);
  state.head<4>() << rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3), rng.uniform(-0.25, 0.25);
  if (!planar) state[4] = 2.0 + rng.uniform(-0.5, 0.5);
  return Feedback{0.0, state, target, {}};
}

}  // namespace

TEST_CASE("backup_set sampled: where h_b >= 0 the backup input meets the exact condition",
          "[barriers][backup_set][sampled]") {
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  const Vehicle& auv = test::fixture_vehicle("auv");
  const BackupSetBarrier barrier(sampled(1.0), BarrierSoftness{});
  REQUIRE(barrier.linearised());
  test::RandomPoints rng(11);
  double worst = 1.0;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const bool planar = trial % 2 == 0;
    const Vehicle& vehicle = planar ? static_cast<const Vehicle&>(unicycle) : static_cast<const Vehicle&>(auv);
    const Feedback fb = random_feedback(rng, planar);
    const RelativeMotion motion = vehicle.relative_motion(fb);
    const InputBox box = vehicle.input_box(fb, 0.2);
    const BarrierContext ctx{fb, motion, vehicle, &box, nullptr};
    if (barrier.value(ctx) < 0.0) continue;
    const ExactCheck e = barrier.exact(ctx, barrier.fallback_input(ctx));
    worst = std::min(worst, e.residual);
    ++checked;
  }
  // The composed rollout is the one of h_b continued by a sample at rest: no rounding beyond the
  // parabola's vertex, which the two rollouts evaluate on the same nodes.
  INFO("states checked " << checked << ", least exact condition at the backup input " << worst << " m/s");
  CHECK(checked >= 100);
  CHECK(worst >= -1e-9);
}

TEST_CASE("backup_set sampled: at rest the input reaches h_b, where the continuous condition's does not",
          "[barriers][backup_set][sampled]") {
  // At rest 1 m from a target at rest, heading at it: under `brake` a speed change now moves the
  // stop by v^2 / (2 a), nothing to first order; held for a sample it moves the vehicle a dt^2 / 2
  // and its stop (a dt)^2 / (2 a_max) further: the sampled condition's gain on the surge is
  // negative (toward the target), about -(dt^2 / 2 + dt^2 / 2) / dt = -dt for a = a_max.
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  const Feedback fb{0.0, Eigen::Vector4d(1.0, 0.0, M_PI, 0.0), TargetState{}, {}};
  const RelativeMotion motion = unicycle.relative_motion(fb);
  const InputBox box = unicycle.input_box(fb, 0.2);
  const Eigen::VectorXd forward = Eigen::Vector2d(0.1, 0.0);
  const BarrierContext ctx{fb, motion, unicycle, &box, &forward};
  const BackupSetBarrier continuous(BackupSetSettings{0.3, 0.0, 0.0, 1.0, 3.0, 0.1, BackupLaw::brake}, BarrierSoftness{});
  const BackupSetBarrier barrier(sampled(1.0), BarrierSoftness{});
  const BarrierCondition cc = test::condition_at(continuous, unicycle, fb);
  const BarrierCondition cs = barrier.condition(ctx);
  CHECK(std::abs(cc.gain[0]) < 1e-6);
  CHECK(cs.gain[0] < -0.1);
  CHECK(cs.value == Approx(0.7).margin(1e-12));
  // The linearisation is exact at its point (the row aims kSampledTolerance inside).
  CHECK(cs.at(forward) + BackupSetBarrier::kSampledTolerance == Approx(barrier.exact(ctx, forward).residual).margin(1e-9));
}

TEST_CASE("backup_set sampled: the filter applies an input that meets the exact condition wherever h_b >= 0",
          "[barriers][backup_set][sampled][filter]") {
  // The nominal drives at full acceleration straight at the target; with the sampled barrier
  // alone, the applied input meets the exact condition at every random state with h_b >= 0 (the
  // QP's answer, re-linearised, or the backup input).
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  BarrierList list;
  list.push_back(std::make_unique<BackupSetBarrier>(sampled(1.0, 0.03), BarrierSoftness{}));
  CbfFilter filter(std::move(list), unicycle);
  const BackupSetBarrier barrier(sampled(1.0, 0.03), BarrierSoftness{});
  test::RandomPoints rng(12);
  int checked = 0, unmet = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Feedback fb = random_feedback(rng, true);
    const InputBox box = unicycle.input_box(fb, 0.2);
    const RelativeMotion motion = unicycle.relative_motion(fb);
    const BarrierContext ctx{fb, motion, unicycle, &box, nullptr};
    // g >= 0: h_b above the buffered distance.
    if (barrier.value(ctx) < 0.03) continue;
    const double bearing = std::atan2(-fb.state[1], -fb.state[0]);
    const Eigen::Vector2d nominal(0.3, std::remainder(bearing - fb.state[2], 2 * M_PI));
    const FilterResult r = filter.filter(fb, box, nominal);
    ++checked;
    const ExactCheck e = barrier.exact(ctx, r.u);
    if (!e.met) ++unmet;
    CHECK(r.barriers[0].met == e.met);
    CHECK((r.u.array() >= box.lower.array() - 1e-12).all());
    CHECK((r.u.array() <= box.upper.array() + 1e-12).all());
  }
  INFO("states checked " << checked);
  CHECK(checked >= 50);
  CHECK(unmet == 0);
}

TEST_CASE("backup_set sampled: under state feedback the unicycle's true distance never falls below the bound",
          "[barriers][closed_loop][backup_set][sampled]") {
  const auto [runs, out] = test::min_range_study_runs({"unicycle_backup_sampled_state"}, 2);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].name << " seed " << runs[i].noise.seed);
    REQUIRE(out[i].metrics.has_value());
    const RunMetrics& m = *out[i].metrics;
    CHECK(m.range_below_bound_steps == 0);
    CHECK(m.range_min_m >= runs[i].cbf.barriers.of<BackupSetBarrierParams>().distance);
    // Unmet samples are those inside the buffer where recovery at the gain's rate was out of
    // reach (the header).
    CHECK(m.barrier(BarrierKind::backup_set).unmet_steps < 100);
  }
}

TEST_CASE("backup_set sampled keys: the rollout step divides the sample period", "[io][barriers][backup_set][sampled]") {
  using Catch::Matchers::Contains;
  const std::string unicycle = test::source_path("scenarios/paper/table1/output_cbf.yaml");
  CHECK(io::validate_scenario(unicycle, {"filter.barriers.backup_set.enabled=true",
                                         "filter.barriers.backup_set.condition=sampled"})
            .empty());
  const std::vector<std::string> found =
      io::validate_scenario(unicycle, {"filter.barriers.backup_set.enabled=true", "filter.barriers.backup_set.condition=sampled",
                                       "filter.barriers.backup_set.step=0.15"});
  REQUIRE(found.size() == 1);
  CHECK_THAT(found[0], Contains("filter.barriers.backup_set.step: expected with condition sampled, a whole fraction of "
                                "simulation.dt = 0.2"));
  // The continuous condition takes any step within the horizon.
  CHECK(io::validate_scenario(unicycle, {"filter.barriers.backup_set.enabled=true", "filter.barriers.backup_set.step=0.15"})
            .empty());
}
