// A team in one file (docs/model/teams.md, "The file"): the top level is every tracker's default,
// each entry is read over it as a full scenario; what does not make a team is one located line.

#include <catch2/catch.hpp>

#include <string>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "scenario_refusal.hpp"

using namespace obs_track;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string refusal(const std::string& text) { return test::scenario_refusal(text, "t.yaml"); }

const std::string kTop =
    "schema_version: 1\nvehicle:\n  type: speed_unicycle\nestimation:\n  unknown: target\nranging:\n  period: 2\n";

std::string team_of(const std::string& team, const std::string& trackers) { return kTop + team + "trackers:\n" + trackers; }

const std::string kTwo = "  - initial:\n      relative_position: [0, -50]\n  - initial:\n      relative_position: [40, 0]\n";

}  // namespace

TEST_CASE("a team's trackers are the top level with each entry over it", "[io][team]") {
  const Scenario sc = io::load_scenario_text(
      team_of("team:\n  estimation: distributed\n",
              "  - noise:\n      range_std: 2\n  - initial:\n      relative_position: [40, 0]\n    hears: []\n"),
      "t.yaml");
  REQUIRE(sc.is_team());
  REQUIRE(sc.trackers.size() == 2);
  CHECK(sc.team.estimation == TeamEstimation::distributed);
  CHECK(sc.trackers[0].estimator == EstimatorKind::target_cv);  // from the top level
  CHECK(sc.trackers[1].ranging.period == 2.0);
  CHECK(sc.trackers[1].initial.relative_position[0] == 40.0);
  // The default graph is the ring: tracker 1 hears 2; tracker 2's entry hears nobody.
  CHECK(sc.team.hears[0] == std::vector<int>{1});
  CHECK(sc.team.hears[1].empty());
  CHECK(sc.team.follows[1] == std::vector<int>{0});
  // A map entry merges key by key: tracker 1's noise keeps the top level's other keys.
  const Scenario top = io::load_scenario_text(kTop, "t.yaml");
  CHECK(sc.trackers[0].initial.relative_position == top.initial.relative_position);
}

TEST_CASE("a vehicle section that names its type replaces the top level's: mixed teams", "[io][team]") {
  const Scenario sc = io::load_scenario_text(
      "schema_version: 1\nvehicle:\n  type: speed_unicycle\n  speed_max: 1.5\nestimation:\n  unknown: target\n"
      "trackers:\n  - {}\n  - vehicle:\n      type: unicycle\n    initial:\n      relative_position: [40, 0]\n",
      "t.yaml");
  CHECK(sc.trackers[0].vehicle == VehicleKind::speed_unicycle);
  CHECK(sc.trackers[1].vehicle == VehicleKind::unicycle);
}

TEST_CASE("what does not make a team is one located line, exit 2", "[io][team]") {
  CHECK_THAT(refusal(kTop + "trackers: []\n"),
             StartsWith("t.yaml:8:11: trackers: expected a list of at least one tracker"));
  CHECK_THAT(refusal(kTop + "team:\n  estimation: distributed\n"), Contains("a team needs its trackers"));
  CHECK_THAT(refusal(team_of("", "  - hears: [3]\n  - initial:\n      relative_position: [40, 0]\n")),
             StartsWith("t.yaml:9:13: trackers[1].hears[0]: expected a tracker number from 1 to 2 (the team has 2), got '3'"));
  CHECK_THAT(refusal(team_of("", "  - follows: [1]\n  - initial:\n      relative_position: [40, 0]\n")),
             Contains("trackers[1].follows[0]: a tracker cannot name itself (1)"));
  CHECK_THAT(refusal(team_of("", "  - {}\n  - {}\n")),
             Contains("tracker 2: starts 0 m from tracker 1 (initial.relative_position): two trackers cannot start at one point"));
  CHECK_THAT(refusal(team_of("", "  - target:\n      type: circle\n" + kTwo.substr(kTwo.find("  - initial", 4)))),
             Contains("tracker 1: target is the team's (one target, one clock, one seed): set it at the top level"));
  CHECK_THAT(refusal(team_of("", "  - noise:\n      seed: 4\n" + kTwo.substr(kTwo.find("  - initial", 4)))),
             Contains("tracker 1: noise.seed is the team's"));
  // A tracker is checked as a one-tracker file is, its problems named by the tracker.
  CHECK_THAT(refusal(team_of("", kTwo + "    noise:\n      range_std: -1\n")),
             StartsWith("t.yaml:14:18: tracker 2: noise.range_std: expected"));
  // A mixed team where a barrier cannot apply to one vehicle: a speed-commanded vehicle takes no
  // acceleration barrier.
  CHECK_THAT(refusal("schema_version: 1\nestimation:\n  unknown: target\nfilter:\n  type: cbf\n"
                     "trackers:\n  - {}\n  - vehicle:\n      type: speed_unicycle\n    initial:\n      relative_position: [40, 0]\n"),
             Contains("tracker 2: filter.barriers"));
  CHECK_THAT(refusal(team_of("team:\n  estimation: distributed\n  link:\n    message_budget: 40\n", kTwo)),
             Contains("team.link.message_budget: expected at least 64 bytes"));
  CHECK_THAT(refusal(team_of("team:\n  link:\n    period: 0.25\n", kTwo)),
             Contains("team.link.period: expected a whole number of simulation.dt"));
  CHECK_THAT(refusal(team_of("team:\n  bogus: 1\n", kTwo)), Contains("team.bogus"));
  CHECK_THAT(refusal("schema_version: 1\nteam:\n  estimation: centralized\ntrackers:\n  - {}\n  - initial:\n"
                     "      relative_position: [40, 0]\n"),
             Contains("team.estimation: centralized estimates the target: tracker 1 has estimation.unknown: tracker"));
  CHECK_THAT(refusal("schema_version: 1\nteam:\n  coordination:\n    gain: 0.1\ntrackers:\n  - {}\n  - initial:\n"
                     "      relative_position: [40, 0]\n"),
             Contains("team.coordination: coordinates the path parameters of pursuit_circle"));
  // The path parameters over the link ride on the estimates' messages: a team that sends none is
  // refused, and a message budget counts the two values they add.
  CHECK_THAT(refusal(team_of("team:\n  coordination:\n    sharing: link\n", kTwo)),
             Contains("team.coordination.sharing: link carries the path parameters in the estimates' messages, and "
                      "team.estimation independent sends none"));
  CHECK_THAT(refusal(team_of("team:\n  estimation: distributed\n  coordination:\n    sharing: link\n  link:\n"
                             "    message_budget: 64\n", kTwo)),
             Contains("team.link.message_budget: expected at least 72 bytes"));
  CHECK_THAT(refusal(team_of("team:\n  coordination:\n    sharing: radio\n", kTwo)),
             Contains("team.coordination.sharing"));
}

TEST_CASE("a team's resolved scenario.yaml reads back as the same team", "[io][team]") {
  const Scenario sc = io::load_scenario(std::string(OBS_TRACK_SOURCE_DIR) + "/scenarios/localization/three_trackers.yaml");
  const std::string text = io::scenario_to_yaml(sc);
  const Scenario again = io::load_scenario_text(text, "again.yaml");
  const std::string again_text = io::scenario_to_yaml(again);
  CHECK(again_text.substr(again_text.find("schema_version")) == text.substr(text.find("schema_version")));
  CHECK(again.trackers.size() == 3);
  CHECK(again.team.hears == sc.team.hears);
  CHECK(again.team.follows == sc.team.follows);
}

TEST_CASE("a --set reaches one tracker by its number: trackers.N.KEY", "[io][team]") {
  const std::string path = std::string(OBS_TRACK_SOURCE_DIR) + "/scenarios/localization/three_trackers.yaml";
  const Scenario sc = io::load_scenario(path, {"trackers.2.noise.range_std=2", "trackers.3.hears=[2]"});
  const Scenario plain = io::load_scenario(path);
  // Tracker 2's noise alone: its entry written with the new value, the others' with the old.
  const std::string text = io::scenario_to_yaml(sc);
  const std::size_t second = text.find("  - hears: [3]"), third = text.find("  - hears: [2]");
  REQUIRE(second != std::string::npos);
  REQUIRE(third != std::string::npos);
  CHECK(text.substr(second, third - second).find("range_std: 2.0") != std::string::npos);
  CHECK(text.substr(third).find("range_std: 0.5") != std::string::npos);
  CHECK(sc.team.hears[2] == std::vector<int>{1});
  CHECK(sc.trackers[0].initial.relative_position == plain.trackers[0].initial.relative_position);
  auto problems = io::validate_scenario(path, {"trackers.2.noise.range_std=-1"});
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], StartsWith("--set trackers.2.noise.range_std=-1: tracker 2: noise.range_std: expected"));
  problems = io::validate_scenario(path, {"trackers.4.noise.range_std=1"});
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], Contains("'trackers' is a list of 3 items: expected an item number from 1 to 3, got '4'"));
  problems = io::validate_scenario(path, {"trackers.2.hears=[5]"});
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], StartsWith("--set trackers.2.hears=[5]: trackers[2].hears[0]: expected a tracker number"));
}

TEST_CASE("ranges between trackers: both ends estimate their own positions, one located line otherwise", "[io][team]") {
  // The paper's problem (estimation.unknown: tracker, the default).
  const std::string own = "schema_version: 1\n";
  const std::string two = "trackers:\n  - ranges_to: [2]\n  - initial:\n      relative_position: [40, 0]\n";
  const Scenario sc = io::load_scenario_text(own + two, "t.yaml");
  CHECK(sc.team.ranges_to == std::vector<std::vector<int>>{{1}, {}});
  CHECK(sc.team.has_tracker_ranges());
  CHECK(sc.team.tracker_ranges.update == TeammateRangeRule::split_covariance_intersection);
  CHECK_THAT(refusal(own + "trackers:\n  - ranges_to: [1]\n  - initial:\n      relative_position: [40, 0]\n"),
             StartsWith("t.yaml:3:17: trackers[1].ranges_to[0]: a tracker cannot name itself (1)"));
  CHECK_THAT(refusal(own + "trackers:\n  - ranges_to: [3]\n  - initial:\n      relative_position: [40, 0]\n"),
             Contains("trackers[1].ranges_to[0]: expected a tracker number from 1 to 2 (the team has 2), got '3'"));
  CHECK_THAT(refusal(own + "trackers:\n  - ranges_to: 2\n  - initial:\n      relative_position: [40, 0]\n"),
             Contains("trackers[1].ranges_to: expected a list of tracker numbers"));
  // A tracker that knows its own position (the target's estimator) learns nothing from a range
  // to a teammate, and sends no estimate of its position to range against.
  CHECK_THAT(refusal(team_of("", "  - ranges_to: [2]\n" + kTwo.substr(kTwo.find("  - initial", 4)))),
             StartsWith("t.yaml:9:16: trackers[1].ranges_to: tracker 1 has estimation.unknown: target and knows its own "
                        "position"));
  CHECK_THAT(refusal(own + "trackers:\n  - ranges_to: [2]\n  - initial:\n      relative_position: [40, 0]\n"
                     "    estimation:\n      unknown: target\n      estimator: target_cv\n    vehicle:\n"
                     "      type: speed_unicycle\n"),
             Contains("trackers[1].ranges_to: tracker 2 has estimation.unknown: target and sends no estimate"));
  // Late ranges re-run a tracker's filter with its teammates' ranges again (sim/measurement_history.hpp).
  CHECK(io::load_scenario_text(own + "ranging:\n  delay: 0.4\n" + two, "t.yaml").trackers.at(0).ranging.delay == 0.4);
  CHECK_THAT(refusal(own + "team:\n  tracker_ranges:\n    period: 0.3\n" + two),
             Contains("team.tracker_ranges.period: expected a whole number of simulation.dt (0.2 s), got 0.3"));
  CHECK_THAT(refusal(own + "team:\n  tracker_ranges:\n    range_std: 0\n" + two),
             Contains("team.tracker_ranges.range_std"));
  CHECK_THAT(refusal(own + "team:\n  tracker_ranges:\n    update: naive\n" + two),
             Contains("team.tracker_ranges.update"));
}

TEST_CASE("a team with ranges between trackers reads back from its scenario.yaml", "[io][team]") {
  const Scenario sc =
      io::load_scenario(std::string(OBS_TRACK_SOURCE_DIR) + "/scenarios/studies/teams/paper_problem_ranges.yaml");
  REQUIRE(sc.trackers.size() == 3);
  CHECK(sc.team.ranges_to == std::vector<std::vector<int>>{{1, 2}, {0, 2}, {0, 1}});
  const std::string text = io::scenario_to_yaml(sc);
  const Scenario again = io::load_scenario_text(text, "again.yaml");
  const std::string again_text = io::scenario_to_yaml(again);
  CHECK(again_text.substr(again_text.find("schema_version")) == text.substr(text.find("schema_version")));
  CHECK(again.team.ranges_to == sc.team.ranges_to);
  CHECK(again.team.tracker_ranges.update == sc.team.tracker_ranges.update);
  CHECK(again.team.tracker_ranges.range_std == sc.team.tracker_ranges.range_std);
}
