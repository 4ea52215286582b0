// The team barriers (control/barriers/separation_barrier.hpp, team_information_barrier.hpp):
// their values, their look-ahead against the geometry computed directly, and in a team's closed
// loop, separation kept and the geometry spread.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "obs_track/control/barriers/separation_barrier.hpp"
#include "obs_track/control/barriers/team_information_barrier.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/team_record.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "sample_checks.hpp"
#include "scenario_refusal.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

Eigen::Vector2d at_angle(double a, double r = 30.0) { return {r * std::cos(a), r * std::sin(a)}; }

// The speed unicycle of a target-localization scenario (the team barriers' usual tracker).
std::unique_ptr<Vehicle> speed_unicycle() {
  const Scenario sc = io::load_scenario_text("schema_version: 1\nvehicle:\n  type: speed_unicycle\nestimation:\n  unknown: target\n", "s.yaml");
  return std::move(build_parts(sc).vehicle);
}

}  // namespace

TEST_CASE("the team's information share: 1 evenly spread, 0 in line with the target", "[barriers][team]") {
  const double third = 2.0 * std::numbers::pi / 3.0;
  CHECK(team_information_share({at_angle(0.0), at_angle(third), at_angle(2 * third)}) == Approx(1.0));
  CHECK(team_information_share({at_angle(0.3), at_angle(0.3, 50.0), at_angle(0.3 + std::numbers::pi)}) ==
        Approx(0.0).margin(1e-12));
  // Two at right angles: det = 1, N^2 / 4 = 1.
  CHECK(team_information_share({at_angle(0.0), at_angle(std::numbers::pi / 2)}) == Approx(1.0));
  // A tracker on the target informs nothing.
  CHECK(team_information_share({Eigen::Vector2d::Zero(), at_angle(1.0)}) == 0.0);
}

TEST_CASE("the team barriers ahead: the look-ahead geometry, exactly", "[barriers][team]") {
  const std::unique_ptr<Vehicle> vehicle = speed_unicycle();
  // The tracker at (10, 0) relative to a target at the origin moving (0, 0.3), heading north;
  // another at (30, 5) moving (-1, 0).
  TargetState target;
  target.position = Eigen::Vector2d::Zero();
  target.velocity = Eigen::Vector2d(0.0, 0.3);
  target.acceleration = Eigen::Vector2d::Zero();
  target.depth = 0.0;
  TeamView team;
  team.positions = {Eigen::Vector2d(30.0, 5.0)};
  team.velocities = {Eigen::Vector2d(-1.0, 0.0)};
  Eigen::VectorXd state(4);
  state << 10.0, 0.0, std::numbers::pi / 2, 1.0;
  const Feedback fb{0.0, state, target, Eigen::MatrixXd(), &team};
  const RelativeMotion motion = vehicle->relative_motion(fb);
  Eigen::VectorXd u(2);
  u << 1.5, 0.0;  // straight on at 1.5 m/s
  const BarrierContext ctx{fb, motion, *vehicle, nullptr, &u};
  const double T = 2.0;
  const SeparationBarrier sep(5.0, T, BarrierSoftness{});
  // Ahead: the tracker at (10, 3) (1.5 m/s north for 2 s), the other at (28, 5), the target at (0, 0.6).
  const Eigen::Vector2d me(10.0, 3.0), other(28.0, 5.0);
  // Separation answers for this tracker's displacement (0, 3) only: c = 2 (p - p_j) . delta + h / 2
  // with p - p_j = (-20, -5) now and h = 425 - 25 (one other tracker: the smooth minimum is c).
  CHECK(sep.exact(ctx, u).residual == Approx(2.0 * (-5.0 * 3.0) + 0.5 * 400.0).epsilon(1e-9));
  CHECK(sep.value(ctx) == Approx(Eigen::Vector2d(20.0, 5.0).squaredNorm() - 25.0));
  // Standing still meets it wherever h >= 0: c = h / 2.
  const Eigen::VectorXd stop = Eigen::VectorXd::Zero(2);
  CHECK(sep.exact(ctx, stop).residual == Approx(200.0));
  const TeamInformationBarrier info(0.5, T, BarrierSoftness{});
  const Eigen::Vector2d q(0.0, 0.6);
  CHECK(info.exact(ctx, u).residual == Approx(team_information_share({me - q, other - q}) - 0.5).epsilon(1e-9));
  // The linearised row is exact at the input it was taken about.
  const BarrierCondition c = sep.condition_about(ctx, u);
  CHECK(c.at(u) == Approx(sep.exact(ctx, u).residual).epsilon(1e-6));
}

TEST_CASE("a tracker alone is refused a team barrier; a team of one too", "[barriers][team][io]") {
  auto refusal = [](const std::string& text) { return test::scenario_refusal(text, "s.yaml"); };
  const std::string top = "schema_version: 1\nvehicle:\n  type: speed_unicycle\nestimation:\n  unknown: target\n"
                          "filter:\n  type: cbf\n  barriers:\n    det_op:\n      enabled: false\n    separation:\n"
                          "      enabled: true\n";
  CHECK_THAT(refusal(top), Catch::Matchers::StartsWith("s.yaml:12:16: filter.barriers.separation.enabled: barrier separation "
                                                       "keeps a team's trackers apart"));
  CHECK_THAT(refusal(top + "trackers:\n  - {}\n"), Catch::Matchers::Contains("a team barrier needs at least two trackers"));
  CHECK_THAT(refusal(top + "trackers:\n  - initial:\n      relative_position: [0, -50]\n  - initial:\n"
                           "      relative_position: [3, -50]\n"),
             Catch::Matchers::Contains("within tracker 1's filter.barriers.separation.distance 10 m"));
}

namespace {

// N trackers starting 12 m apart in a row 50 m south of the target, all pursuing the same point
// of the circle (phase 0, no coordination): without a barrier they close on one another.
std::string bunched_team(int n) {
  std::string text = "schema_version: 1\nvehicle:\n  type: speed_unicycle\ntarget:\n  type: meander\n  start: [0, 0]\n"
                     "  drift: [0, 0.3]\n  amplitude: [20, 0]\n  angular_rate: 0.01\n  phase: [3.141592653589793, 0]\n"
                     "ranging:\n  period: 2\nestimation:\n  unknown: target\n  target_cv:\n"
                     "    initial_position: [-20, -15]\n    initial_velocity: [-0.5, 0.5]\n"
                     "    initial_variance: [250, 150, 0.5, 0.5]\n    process_variance_rate: [0.01, 0.01, 0.001, 0.001]\n"
                     "    range_variance: 10\ncontroller:\n  pursuit_circle:\n    path_gain: 0.1\n"
                     "filter:\n  type: cbf\n  barriers:\n    det_op:\n      enabled: false\n    separation:\n"
                     "      enabled: true\n      distance: 10\nfeedback: state\nsimulation:\n  duration: 450\n  dt: 0.1\n"
                     "team:\n  estimation: distributed\ntrackers:\n";
  for (int i = 0; i < n; ++i) {
    text += "  - initial:\n      relative_position: [" + std::to_string(12.0 * (i - (n - 1) / 2.0)) + ", -50]\n";
  }
  return text;
}

}  // namespace

TEST_CASE("separation: never below its bound under state feedback, 20 seeds, N = 3 and N = 6", "[barriers][team][regression]") {
  for (const int n : {3, 6}) {
    const Scenario base = io::load_scenario_text(bunched_team(n), "bunched.yaml");
    double least = 1e9;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Scenario sc = base;
      sc.noise.seed = seed;
      DiscardingTeamSink sink;
      least = std::min(least, run_team(sc, sink).metrics.separation_min_m);
    }
    INFO("N = " << n << ": least separation over 20 seeds " << least << " m");
    CHECK(least >= 10.0);
    // Without the barrier the same team closes to within a few metres.
    Scenario off = base;
    for (Scenario& t : off.trackers) t.filter = FilterKind::none;
    DiscardingTeamSink sink;
    CHECK(run_team(off, sink).metrics.separation_min_m < 5.0);
  }
}

namespace {

// Keeps every tracker's rows.
struct RowsSink final : TeamSink {
  std::vector<std::vector<SampleRecord>> trackers;
  void add(const TeamSample&, const std::vector<const SampleRecord*>& rows) override {
    trackers.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) trackers[i].push_back(*rows[i]);
  }
};


// A team scenario's three endings, as the one-tracker combination test has them
// (tests/sim/test_every_combination.cpp): a located refusal, a one-line run error, or finite
// results with every barrier's value and residual finite at every sample the filter ran and no
// sample called "inactive" (u_nom kept) where a condition is not met.
void check_team(const std::string& text, const std::string& label, test::Tally& tally) {
  INFO(label);
  Scenario sc;
  try {
    sc = io::load_scenario_text(text, "team.yaml");
  } catch (const io::ScenarioError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.rfind("team.yaml", 0) == 0);
    ++tally.refused;
    return;
  }
  RowsSink rows;
  TeamResult result;
  if (!test::finished_run(tally, [&] { result = run_team(sc, rows); })) return;
  for (std::size_t i = 0; i < result.trackers.size(); ++i)
    CHECK_NOTHROW(check_finite(result.trackers[i].metrics, result.labels.trackers[i].barrier_names));
  CHECK(std::isfinite(result.metrics.separation_min_m));
  for (const std::vector<SampleRecord>& tracker : rows.trackers) {
    const test::SampleFaults faults = test::sample_faults(tracker);
    CHECK(faults.nonfinite == 0);
    CHECK(faults.inactive_unmet == 0);
  }
}

std::string team_text(VehicleKind vehicle, bool information, bool separation, bool soft, FeedbackKind feedback,
                      const std::vector<std::string>& starts) {
  const std::string softness = soft ? "true" : "false";
  std::string text = "schema_version: 1\nvehicle:\n  type: " + std::string(to_string(vehicle)) +
                     "\nfilter:\n  type: cbf\n  barriers:\n    det_op:\n      enabled: false\n"
                     "    team_information:\n      enabled: " + (information ? "true" : "false") +
                     "\n      soft: " + softness + "\n    separation:\n      enabled: " + (separation ? "true" : "false") +
                     "\n      distance: 10\n      soft: " + softness + "\nfeedback: " + to_string(feedback) +
                     "\nsimulation:\n  duration: 4\ntrackers:\n";
  for (const std::string& start : starts) text += "  - initial:\n      relative_position: " + start + "\n";
  return text;
}

}  // namespace

TEST_CASE("the team barriers at their singular points: trackers on the target, on one another, a hair apart",
          "[barriers][team][combinations]") {
  // The barriers' own values where the geometry is singular, on the speed unicycle: the other
  // tracker at this one's place, both on the target, one a hair (1e-300 m) from it.
  const std::unique_ptr<Vehicle> vehicle = speed_unicycle();
  TargetState target;
  target.position = Eigen::Vector2d(3.0, -2.0);
  target.velocity = Eigen::Vector2d(0.0, 0.3);
  target.acceleration = Eigen::Vector2d::Zero();
  const SeparationBarrier sep(5.0, 2.0, BarrierSoftness{});
  const TeamInformationBarrier info(0.5, 2.0, BarrierSoftness{});
  struct Case {
    const char* what;
    Eigen::Vector2d own_relative, other_absolute;
  };
  const Case cases[] = {
      {"another tracker at this one's place", {10.0, 0.0}, target.position + Eigen::Vector2d(10.0, 0.0)},
      {"both on the target", {0.0, 0.0}, target.position},
      {"this one on the target", {0.0, 0.0}, target.position + Eigen::Vector2d(0.0, 30.0)},
      {"the other a hair from the target", {0.0, 20.0}, target.position + Eigen::Vector2d(1e-300, 0.0)},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    TeamView team;
    team.positions = {c.other_absolute};
    team.velocities = {Eigen::Vector2d::Zero()};
    Eigen::VectorXd state(4);
    state << c.own_relative.x(), c.own_relative.y(), 0.0, 0.0;  // standing still
    const Feedback fb{0.0, state, target, Eigen::MatrixXd(), &team};
    const RelativeMotion motion = vehicle->relative_motion(fb);
    for (const double speed : {0.0, 1.0}) {
      Eigen::VectorXd u(2);
      u << speed, 0.0;
      const BarrierContext ctx{fb, motion, *vehicle, nullptr, &u};
      for (const Barrier* b : {static_cast<const Barrier*>(&sep), static_cast<const Barrier*>(&info)}) {
        INFO(b->name() << " at speed " << speed);
        CHECK(std::isfinite(b->value(ctx)));
        const BarrierCondition row = b->condition(ctx);
        CHECK(std::isfinite(row.at(u)));
        CHECK(std::isfinite(row.value));
        CHECK(std::isfinite(row.drift));
        CHECK(std::isfinite(b->exact(ctx, u).residual));
      }
    }
    // Coincident trackers are the separation's worst case (h = -d^2), never a NaN.
    if (c.own_relative + target.position == c.other_absolute) {
      const Eigen::VectorXd u = Eigen::VectorXd::Zero(2);
      CHECK(sep.value(BarrierContext{fb, vehicle->relative_motion(fb), *vehicle, nullptr, &u}) == Approx(-25.0));
    }
  }

  // Then whole team runs from such starts, for every vehicle, each barrier alone and both, hard
  // and soft, state and output feedback: a tracker on the target, one 1.1 mm from it (the reader
  // refuses starts closer than 1 mm) and one a hair from it; and, for separation, trackers a
  // hair over its bound apart, pursuing one point (the barrier binding from the first sample).
  // The on-target starts are refused with separation on (they start within its bound): counted.
  test::Tally tally;
  int runs = 0;
  const std::vector<std::string> on_target = {"[0, 0]", "[0.0011, 0]", "[1e-300, 30]"};
  const std::vector<std::string> converging = {"[0, -50]", "[10.000001, -50]", "[-10.000001, -50]"};
  for (const VehicleKind vehicle_kind : kVehicleKinds)
    for (const bool soft : {false, true})
      for (const FeedbackKind feedback : {FeedbackKind::state, FeedbackKind::output})
        for (const auto& [information, separation] : {std::pair{true, false}, {false, true}, {true, true}})
          for (const auto* starts : {&on_target, &converging}) {
            const std::string label = std::string(to_string(vehicle_kind)) + (information ? ", team_information" : "") +
                                      (separation ? ", separation" : "") + (soft ? ", soft, " : ", hard, ") +
                                      to_string(feedback) + " feedback, from " + starts->front() + " " + (*starts)[1];
            check_team(team_text(vehicle_kind, information, separation, soft, feedback, *starts), label, tally);
            ++runs;
          }
  WARN("team singular starts: " << runs << " teams, " << tally.finished << " finished, " << tally.failed
                                << " failed with a reason, " << tally.refused << " refused");
  CHECK(tally.finished > 0);
}
