// Keys declared once (scenario/scenario_keys.hpp): each key's own range refuses what the models
// cannot use, with the key, the range and the value; the listing (`obs_track keys`) and the
// resolved scenario come from the same declarations, so they name the same keys.

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/declared_keys.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/key_range.hpp"

namespace {

using Catch::Matchers::Contains;

void leaf_paths(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string path = prefix + it->first.Scalar();
    if (it->second.IsMap()) {
      leaf_paths(it->second, path + ".", out);
    } else {
      out.insert(path);
    }
  }
}

}  // namespace

TEST_CASE("a key range prints as an interval with open and closed ends", "[io][keys]") {
  using obs_track::KeyRange;
  CHECK(KeyRange::positive.text() == " > 0");
  CHECK(KeyRange::non_negative.text() == " >= 0");
  CHECK(KeyRange::any.text().empty());
  CHECK(KeyRange::unit_interval.text() == " in [0, 1]");
  CHECK(KeyRange::positive.at_most(3600.0, "s").text() == " in (0, 3600]");
  CHECK(KeyRange::unit_interval.below(1.0, "").text() == " in [0, 1)");
  CHECK(KeyRange::within(10.0, "").text() == " in [-10, 10]");
  CHECK(KeyRange::positive.at_most(2.0, "").contains(2.0));
  CHECK_FALSE(KeyRange::positive.at_most(2.0, "").contains(0.0));
  CHECK_FALSE(KeyRange::unit_interval.below(1.0, "").contains(1.0));
}

TEST_CASE("each key's own bounds refuse values the models cannot use, naming the key, the range and the value",
          "[io][keys]") {
  const std::string unicycle = "schema_version: 1\n";
  const std::string glider = "schema_version: 1\nvehicle: {type: glider}\n";
  struct Case {
    std::string text, set, expected;
  };
  const std::vector<Case> cases = {
      {glider, "controller.backstepping.k_z=1e6",
       "--set controller.backstepping.k_z=1e6: controller.backstepping.k_z: expected a number in (0, 1000] (a time "
       "constant far below the sample period), got '1e6'"},
      {unicycle, "filter.barriers.min_range.distance=1e7",
       "filter.barriers.min_range.distance: expected a number in (0, 10000] (m: ten kilometres, beyond any run's "
       "distances), got '1e7'"},
      {unicycle, "simulation.dt=7200", "simulation.dt: expected a number in (0, 3600]"},
      {unicycle, "filter.gamma=1e6", "filter.gamma: expected a number in (0, 1000]"},
      {glider, "vehicle.delta_max=2", "vehicle.delta_max: expected a number in (0, 1.5708]"},
      {unicycle, "initial.relative_position=[1e5, 0]", "initial.relative_position[0]: expected a number in [-10000, 10000]"},
      // Below a lower end of 0 the message keeps to that end.
      {unicycle, "filter.gamma=-1", "filter.gamma: expected a number > 0, got '-1'"},
  };
  for (const Case& c : cases) {
    INFO(c.set);
    const auto problems = obs_track::io::validate_scenario_text(c.text, "x.yaml", {c.set});
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0], Contains(c.expected));
  }
}

TEST_CASE("obs_track keys lists exactly the keys the resolved scenario writes, for each vehicle", "[io][keys]") {
  const std::vector<obs_track::io::DeclaredKey> keys = obs_track::io::declared_keys();
  for (const obs_track::VehicleKind vehicle : obs_track::kVehicleKinds) {
    const std::string name = obs_track::to_string(vehicle);
    INFO(name);
    std::set<std::string> listed;
    for (const auto& k : keys) {
      // fault.*: written only when set; team.*: only in a team's file.
      if (k.vehicle != name || k.range == "section" || k.key.starts_with("fault.") || k.key.starts_with("team."))
        continue;
      // The default target's keys only: the other paths' are listed under their own type.
      if (k.section.starts_with("target (") && k.section != "target (type: figure8)") continue;
      listed.insert(k.key);
    }
    std::set<std::string> written;
    leaf_paths(YAML::Load(obs_track::io::scenario_to_yaml(obs_track::default_scenario(vehicle))), "", written);
    CHECK(listed == written);
  }
}
