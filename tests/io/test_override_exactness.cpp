// --set is exact: one YAML document per value, a key reached through a YAML alias changed alone,
// and a problem that quotes a huge argument quotes an excerpt of it.

#include <catch2/catch.hpp>

#include <string>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "scenario_refusal.hpp"

using namespace obs_track;
using Catch::Matchers::Contains;

namespace {

const std::string kAliases =
    "schema_version: 1\n"
    "vehicle:\n  type: unicycle\n  speed_max: &s 1.0\n"
    "simulation:\n  duration: *s\n"
    "initial:\n  relative_position: &p [3, 1]\n  estimate_offset: *p\n";

}  // namespace

TEST_CASE("a key reached through a YAML alias is changed alone", "[io][keys][aliases]") {
  const Scenario plain = io::load_scenario_text(kAliases, "a.yaml");
  CHECK(plain.simulation.duration == 1.0);  // the alias reads the anchor's value
  CHECK(plain.initial.estimate_offset[0] == 3.0);

  // The anchor changed: its alias keeps the old value.
  const Scenario a = io::load_scenario_text(kAliases, "a.yaml", {"vehicle.speed_max=2"});
  CHECK(a.simulation.duration == 1.0);
  // The alias's user changed: the anchor keeps its value.
  const Scenario b = io::load_scenario_text(kAliases, "a.yaml", {"simulation.duration=3"});
  CHECK(b.simulation.duration == 3.0);
  // A list shared by an alias, one item changed through one of its users.
  const Scenario c = io::load_scenario_text(kAliases, "a.yaml", {"initial.relative_position.1=5"});
  CHECK(c.initial.relative_position[0] == 5.0);
  CHECK(c.initial.estimate_offset[0] == 3.0);
  CHECK(c.initial.estimate_offset[1] == 1.0);
}

TEST_CASE("a team entry that is an alias of another is changed alone", "[io][keys][aliases][team]") {
  // Tracker 2 is tracker 1 by an alias (the list item itself is shared): setting tracker 2's
  // start rebuilds the list around a copy, and tracker 1 keeps its own.
  const std::string text =
      "schema_version: 1\nvehicle:\n  type: speed_unicycle\nestimation:\n  unknown: target\n"
      "trackers:\n  - &t\n    initial:\n      relative_position: [0, -50]\n  - *t\n";
  const Scenario sc = io::load_scenario_text(text, "t.yaml", {"trackers.2.initial.relative_position=[40, 0]"});
  REQUIRE(sc.trackers.size() == 2);
  CHECK(sc.trackers[0].initial.relative_position[0] == 0.0);
  CHECK(sc.trackers[0].initial.relative_position[1] == -50.0);
  CHECK(sc.trackers[1].initial.relative_position[0] == 40.0);
}

TEST_CASE("a --set value is exactly one YAML document", "[io][keys]") {
  const std::string base = "schema_version: 1\nvehicle:\n  type: unicycle\n";
  CHECK_THAT(test::scenario_refusal(base, "s.yaml", {"filter.gamma=0.3\n---\n0.5"}),
             Contains("--set filter.gamma=0.3\\n---\\n0.5: expected one YAML value, found 2 documents"));
  CHECK_THAT(test::scenario_refusal(base, "s.yaml", {"filter.gamma=0.3\n...\n0.5"}), Contains("found 2 documents"));
  CHECK_NOTHROW(io::load_scenario_text(base, "s.yaml", {"filter.gamma=0.3"}));
}

TEST_CASE("a problem quotes an excerpt of a huge --set argument, and nesting too deep is named", "[io][keys]") {
  const std::string base = "schema_version: 1\nvehicle:\n  type: unicycle\n";
  const std::string huge(100000, 'z');
  const std::string value = test::scenario_refusal(base, "s.yaml", {"vehicle.speed_max=" + huge});
  CHECK(value.size() < 700);
  CHECK_THAT(value, Contains("(100018 characters)"));
  const std::string key = test::scenario_refusal(base, "s.yaml", {"vehicle." + huge + "=1"});
  CHECK(key.size() < 700);
  CHECK_THAT(key, Contains("characters not shown"));

  const std::string deep = "schema_version: 1\na: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  CHECK_THAT(test::scenario_refusal(deep, "d.yaml"), Contains("d.yaml:2:") && Contains("nested too deep"));
  CHECK_THAT(test::scenario_refusal(base, "s.yaml", {"filter.gamma=" + std::string(3000, '[')}),
             Contains("nested too deep"));
}
