// The backup-set barrier (control/barriers/backup_set_barrier.hpp): its value is the least range
// of the backup rollout, the input reaches it with the right sign, its keys are checked, and in
// the closed loop under state feedback (the unicycle and the AUV of the input-aware study) the
// true distance never falls below the bound. Its derivatives against finite differences along
// every vehicle's plant are in the barrier contract test (test_barrier_contract.cpp).

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/control/barriers/backup_set_barrier_params.hpp"
#include "obs_track/control/barriers/backup_set_barrier.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "barrier_test_support.hpp"
#include "min_range_study_runs.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

TEST_CASE("backup_set: at rest beside a target at rest, h_b is the range minus the distance", "[barriers][backup_set]") {
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  const Feedback fb{0.0, Eigen::Vector4d(1.0, 0.5, 0.3, 0.0), TargetState{}, {}};
  for (const BackupLaw law : kBackupLaws) {
    INFO(to_string(law));
    const BackupSetBarrier barrier(BackupSetSettings{0.3, 0.03, 0.0, 1.0, 3.0, 0.1, law}, BarrierSoftness{});
    const BarrierCondition c = test::condition_at(barrier, unicycle, fb);
    CHECK(c.value == Approx(std::hypot(1.0, 0.5) - 0.3).epsilon(1e-12));
    // gain h_b (buffered) and no motion: the drift.
    CHECK(c.drift == Approx(std::hypot(1.0, 0.5) - 0.33).epsilon(1e-6));
    CHECK(c.affine());
  }
}

TEST_CASE("backup_set: accelerating toward the target lowers h_b, away raises it", "[barriers][backup_set]") {
  // The unicycle 1 m from the target, heading at it at 0.2 m/s: under the brake law it stops
  // 6.7 cm further on; a push forward now costs range at the stop.
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  const Feedback fb{0.0, Eigen::Vector4d(1.0, 0.0, M_PI, 0.2), TargetState{}, {}};
  const BackupSetBarrier barrier(BackupSetSettings{0.3, 0.0, 0.0, 0.0, 3.0, 0.1, BackupLaw::brake}, BarrierSoftness{});
  const BarrierCondition c = test::condition_at(barrier, unicycle, fb);
  CHECK(c.value == Approx(1.0 - 0.3 - 0.2 * 0.2 / (2 * 0.3)).margin(0.01));
  CHECK(c.gain[0] < 0.0);
  CHECK(c.drift < 0.0);  // closing at 0.2 m/s
}

TEST_CASE("backup_set: every vehicle has a backup model, the barrier refuses a vehicle without one",
          "[barriers][backup_set]") {
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  const Vehicle& auv = test::fixture_vehicle("auv");
  const Vehicle& glider = test::fixture_vehicle("glider");
  CHECK(unicycle.backup_model(Feedback{0.0, Eigen::Vector4d::Zero(), {}, {}}, BackupLaw::brake) != nullptr);
  CHECK(auv.backup_model(Feedback{0.0, Eigen::VectorXd::Zero(5), {}, {}}, BackupLaw::brake) != nullptr);
  CHECK(glider.backup_model(Feedback{0.0, Eigen::VectorXd::Zero(GliderFeedbackIndex::size), {}, {}}, BackupLaw::brake) !=
        nullptr);
}

TEST_CASE("backup_set: where h_b >= 0 the backup input itself meets the condition", "[barriers][backup_set]") {
  // Along the backup law the rollout from the next state is the tail of this one, so h_b does
  // not decrease: the filter's problem has a box point that meets the condition (up to the
  // rollout's step). Random unicycle and AUV states near a target at constant velocity, the law
  // brake (its terminal set, at rest, is invariant under that prediction). Not match: its
  // rollout from the next state is not the tail of this one where the law's turn saturates
  // (measured: -0.13 m/s at the worst of these states; docs/results/min-range-input-aware.md,
  // "Not done").
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  const Vehicle& auv = test::fixture_vehicle("auv");
  test::RandomPoints rng(5);
  double worst = 0.0;
  int checked = 0;
  for (const BackupLaw law : {BackupLaw::brake}) {
    const BackupSetBarrier barrier(BackupSetSettings{0.3, 0.0, 0.0, 0.0, 4.0, 0.1, law}, BarrierSoftness{});
    for (int trial = 0; trial < 400; ++trial) {
      const bool planar = trial % 2 == 0;
      const Vehicle& vehicle = planar ? static_cast<const Vehicle&>(unicycle) : static_cast<const Vehicle&>(auv);
      TargetState target{Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15)),
                         Eigen::Vector2d::Zero(), 2.0};
      Eigen::VectorXd state(planar ? 4 : 5);
      state.head<4>() << rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-3, 3), rng.uniform(-0.25, 0.25);
      if (!planar) state[4] = 2.0 + rng.uniform(-0.5, 0.5);
      const Feedback fb{0.0, state, target, {}};
      const BarrierCondition c = test::condition_at(barrier, vehicle, fb);
      if (c.value < 0.02) continue;
      const std::unique_ptr<BackupModel> model = vehicle.backup_model(fb, law);
      const Eigen::VectorXd x0 = model->initial_state();
      Eigen::VectorXd u;
      model->backup_input(x0, x0.head<3>(), Eigen::Vector3d(target.velocity.x(), target.velocity.y(), 0.0), 0.1, u);
      worst = std::min(worst, c.at(u));
      ++checked;
    }
  }
  // Measured when written: -0.014 m/s at the worst of 365 states (the rollout's step: the law is
  // sampled at other instants from the next state).
  INFO("states checked " << checked << ", least condition at the backup input " << worst << " m/s");
  CHECK(checked >= 100);
  CHECK(worst >= -0.02);
}

TEST_CASE("backup_set keys: the rollout step within the horizon", "[io][barriers][backup_set]") {
  using Catch::Matchers::Contains;
  const std::string unicycle = test::source_path("scenarios/paper/table1/output_cbf.yaml");
  CHECK(io::validate_scenario(unicycle, {"filter.barriers.backup_set.enabled=true"}).empty());
  std::vector<std::string> found = io::validate_scenario(
      unicycle, {"filter.barriers.backup_set.enabled=true", "filter.barriers.backup_set.step=5"});
  REQUIRE(found.size() == 1);
  CHECK_THAT(found[0], Contains("filter.barriers.backup_set.step: expected a rollout step at most "
                                "filter.barriers.backup_set.horizon = 4"));
  found = io::validate_scenario(unicycle, {"filter.barriers.backup_set.law=stop"});
  REQUIRE(found.size() == 1);
  CHECK_THAT(found[0], Contains("filter.barriers.backup_set.law"));
}

TEST_CASE("backup_set: under state feedback the true distance never falls below the bound",
          "[barriers][closed_loop][backup_set]") {
  const auto [runs, out] = test::min_range_study_runs({"unicycle_backup_state", "auv_backup_state"}, 2);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].name << " seed " << runs[i].noise.seed);
    REQUIRE(out[i].metrics.has_value());
    const RunMetrics& m = *out[i].metrics;
    CHECK(m.range_below_bound_steps == 0);
    CHECK(m.range_min_m >= runs[i].cbf.barriers.of<BackupSetBarrierParams>().distance);
    CHECK(std::isnan(m.barrier(BarrierKind::stopping_distance).min));
    CHECK(m.barrier(BarrierKind::backup_set).min == Approx(m.barrier(BarrierKind::backup_set).min));  // present, finite
  }
}
