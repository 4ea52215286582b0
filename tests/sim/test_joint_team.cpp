// A team's barriers solved jointly (team.barrier_solve: joint, control/joint_solve.hpp) in the
// paper's problem in a team, where every tracker converges on the target: per tracker, with
// each answering for half of every pair, the separation is crossed; jointly, asked at four
// times over the horizon, it is kept to within 0.5 % on every seed. And the refusals.

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/team_record.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

Scenario rendezvous(std::uint64_t seed, const std::string& solve) {
  return io::load_scenario(test::source_path("scenarios/studies/teams/paper_problem_ranges.yaml"),
                           {"filter.type=cbf", "filter.barriers.separation.enabled=true",
                            "filter.barriers.separation.distance=5", "feedback=state", "team.barrier_solve=" + solve,
                            "noise.seed=" + std::to_string(seed)});
}

}  // namespace

TEST_CASE("joint solve: the separation kept where the per-tracker barrier crosses it, seeds 1-10", "[sim][team][joint]") {
  double per_tracker_least = 1e9, joint_least = 1e9, relaxed = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    DiscardingTeamSink sink;
    const TeamResult alone = run_team(rendezvous(seed, "per_tracker"), sink);
    const TeamResult joint = run_team(rendezvous(seed, "joint"), sink);
    per_tracker_least = std::min(per_tracker_least, alone.metrics.separation_min_m);
    joint_least = std::min(joint_least, joint.metrics.separation_min_m);
    relaxed += joint.metrics.joint_relaxed_samples;
    CHECK(alone.metrics.joint_relaxed_samples == 0);
    // An NLopt error (the trackers' own inputs then applied) is rare: 1 sample in 4501 on seed 6.
    CHECK(joint.metrics.joint_solver_errors <= 2);
    INFO("seed " << seed);
    // The estimates are no worse for it (the mean error within 5 %).
    CHECK(joint.metrics.est_err_mean_m < 1.05 * alone.metrics.est_err_mean_m);
  }
  // Measured (docs/results/teams.md): per tracker 4.68 m at worst over these seeds; jointly 4.99.
  CHECK(per_tracker_least < 4.8);
  CHECK(joint_least > 0.995 * 5.0);
  // To keep the pairs the joint solve gave up the observability barrier at some samples.
  CHECK(relaxed > 0);
}

TEST_CASE("joint solve: refused without a team barrier or a CBF filter, one located line", "[sim][team][joint]") {
  const std::string path = test::source_path("scenarios/studies/teams/paper_problem_ranges.yaml");
  try {
    io::load_scenario(path, {"filter.type=cbf", "team.barrier_solve=joint"});
    FAIL("expected a refusal");
  } catch (const io::ScenarioError& e) {
    REQUIRE(e.errors().size() == 1);
    CHECK_THAT(e.errors().front(),
               Catch::Contains("team.barrier_solve: joint solves the team's barriers together, and no tracker has one"));
    CHECK_THAT(e.errors().front(), Catch::StartsWith("--set team.barrier_solve=joint: "));
  }
  try {
    io::load_scenario(path, {"team.barrier_solve=joint"});
    FAIL("expected a refusal");
  } catch (const io::ScenarioError& e) {
    REQUIRE(e.errors().size() == 1);
    CHECK_THAT(e.errors().front(), Catch::Contains("tracker 1 has filter.type: none (expected cbf on every tracker"));
  }
}
