// Every registered barrier at once, hard and soft, on every registered vehicle, under state and
// output feedback: the run ends with finite results (exit 0's promise) or a located refusal of
// the scenario, never a signal or a write past the end of a solver's arrays. Loops over the
// registries, so a new vehicle or barrier is covered the day it is registered.

#include <catch2/catch.hpp>
#include <string>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/team_record.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("every barrier enabled, hard and soft, on every vehicle: finite results or a located refusal",
          "[barriers][closed_loop][contract]") {
  for (const VehicleKind kind : kVehicleKinds) {
    for (const bool soft : {false, true}) {
      for (const FeedbackKind feedback : {FeedbackKind::state, FeedbackKind::output}) {
        DYNAMIC_SECTION("vehicle " << to_string(kind) << (soft ? ", soft" : ", hard") << ", feedback "
                                   << to_string(feedback)) {
          std::vector<std::string> sets = {"vehicle.type=" + std::string(to_string(kind)), "filter.type=cbf",
                                           "feedback=" + std::string(to_string(feedback)),
                                           "simulation.duration=10"};
          for (const BarrierKind b : kBarrierKinds) {
            if (needs_team(b)) continue;  // a team's: the team case below
            const std::string key = std::string("filter.barriers.") + to_string(b);
            sets.push_back(key + ".enabled=true");
            sets.push_back(key + ".soft=" + (soft ? "true" : "false"));
          }
          Scenario sc;
          try {
            sc = io::load_scenario_text("schema_version: 1\n", "every_barrier.yaml", sets);
          } catch (const io::ScenarioError& e) {
            // A located refusal: the file or key and what is expected.
            const std::string what = e.what();
            INFO(what);
            // The key as the file gives it, or the --set that gave it.
            CHECK((what.find("every_barrier.yaml") != std::string::npos || what.find("--set filter.barriers.") == 0));
            CHECK(what.find("filter.barriers.") != std::string::npos);
            continue;
          }
          const RunRecord record = run_closed_loop(sc);
          CHECK(record.samples.size() == 51u);
          const RunMetrics m = compute_metrics(record);
          CHECK_NOTHROW(check_finite(m, record.labels.barrier_names));
          std::size_t team_barriers = 0;
          for (const BarrierKind b : kBarrierKinds) team_barriers += needs_team(b) ? 1 : 0;
          CHECK(record.labels.barrier_names.size() == kBarrierCount - team_barriers);
        }
      }
    }
  }
}

// The same for a team of two of each vehicle, with every barrier, the team's included.
TEST_CASE("every barrier enabled on a team of two of every vehicle: finite results or a located refusal",
          "[barriers][closed_loop][contract][team]") {
  for (const VehicleKind kind : kVehicleKinds) {
    for (const bool soft : {false, true}) {
      DYNAMIC_SECTION("vehicle " << to_string(kind) << (soft ? ", soft" : ", hard")) {
        std::vector<std::string> sets = {"vehicle.type=" + std::string(to_string(kind)), "filter.type=cbf",
                                         "simulation.duration=10"};
        for (const BarrierKind b : kBarrierKinds) {
          const std::string key = std::string("filter.barriers.") + to_string(b);
          sets.push_back(key + ".enabled=true");
          sets.push_back(key + ".soft=" + (soft ? "true" : "false"));
        }
        Scenario sc;
        try {
          sc = io::load_scenario_text(
              "schema_version: 1\ntrackers:\n  - {}\n  - initial:\n      relative_position: [60, 0]\n",
              "every_barrier_team.yaml", sets);
        } catch (const io::ScenarioError& e) {
          const std::string what = e.what();
          INFO(what);
          CHECK((what.find("every_barrier_team.yaml") != std::string::npos || what.find("--set filter.barriers.") == 0));
          CHECK(what.find("filter.barriers.") != std::string::npos);
          continue;
        }
        DiscardingTeamSink sink;
        TeamResult r;
        try {
          r = run_team(sc, sink);
        } catch (const std::exception& e) {
          // A run that ends with its reason (exit 3), as a tracker alone's can with every soft
          // barrier from some starts: the CBF filter's QP with every barrier relaxed.
          const std::string what = e.what();
          INFO(what);
          CHECK(what.find("solver failure") != std::string::npos);
          continue;
        }
        REQUIRE(r.trackers.size() == 2u);
        for (const RunResult& t : r.trackers) {
          CHECK_NOTHROW(check_finite(t.metrics, t.labels.barrier_names));
          CHECK(t.labels.barrier_names.size() == kBarrierCount);
        }
      }
    }
  }
}
