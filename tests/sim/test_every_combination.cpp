// Every combination of the registered parts, in short closed loops: every vehicle x every target
// path x every one-tracker barrier alone and all of them together x hard and soft x state and
// output feedback, and every vehicle from the singular starts (the tracker on the target, or a
// hair from it) with every barrier. Each ends in one of three ways, never another:
//   - a located refusal of the scenario (the key and what is expected), exit 2's;
//   - a run error with its one-line reason, exit 3's;
//   - finite results (exit 0's promise), with every barrier's value and residual finite at every
//     sample the filter ran, and no sample the filter calls "inactive" (u_nom kept) where a
//     barrier's condition is not met.
// It loops over the registries, so a part registered tomorrow is covered by it; it runs in CI's
// sanitizer stage with the rest of the suite (ASan and UBSan: a write past an array's end or an
// undefined operation in any combination is a report, not a pass).

#include <catch2/catch.hpp>
#include <string>

#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/targets/target_kind.hpp"
#include "sample_checks.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {


// One combination: load, run, check. `label` names it in a failure.
void check_combination(const std::vector<std::string>& sets, const std::string& label, test::Tally& tally) {
  INFO(label);
  Scenario sc;
  try {
    sc = io::load_scenario_text("schema_version: 1\n", "combination.yaml", sets);
  } catch (const io::ScenarioError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK((what.find("combination.yaml") != std::string::npos || what.find("--set ") == 0));
    ++tally.refused;
    return;
  }
  RunRecord record;
  if (!test::finished_run(tally, [&] { record = run_closed_loop(sc); })) return;
  const RunMetrics m = compute_metrics(record);
  CHECK_NOTHROW(check_finite(m, record.labels.barrier_names));
  const test::SampleFaults faults = test::sample_faults(record.samples);
  CHECK(faults.nonfinite == 0);
  CHECK(faults.inactive_unmet == 0);
}

std::vector<std::string> base_sets(VehicleKind vehicle, FeedbackKind feedback) {
  return {"vehicle.type=" + std::string(to_string(vehicle)), "filter.type=cbf",
          "feedback=" + std::string(to_string(feedback)), "simulation.duration=3"};
}

void enable(std::vector<std::string>& sets, BarrierKind b, bool soft) {
  const std::string key = std::string("filter.barriers.") + to_string(b);
  sets.push_back(key + ".enabled=true");
  sets.push_back(key + ".soft=" + (soft ? "true" : "false"));
}

}  // namespace

TEST_CASE("every combination of vehicle, target path, barriers, softness and feedback: a refusal, a reason or finite results",
          "[combinations][barriers][closed_loop][contract]") {
  test::Tally tally;
  int combinations = 0;
  for (const VehicleKind vehicle : kVehicleKinds) {
    for (const TargetKind target : kTargetKinds) {
      // Each barrier alone, then all of them (index kBarrierCount).
      for (std::size_t chosen = 0; chosen <= kBarrierCount; ++chosen) {
        if (chosen < kBarrierCount && needs_team(kBarrierKinds[chosen])) continue;  // a team's: test_team_barriers
        for (const bool soft : {false, true}) {
          for (const FeedbackKind feedback : {FeedbackKind::state, FeedbackKind::output}) {
            std::vector<std::string> sets = base_sets(vehicle, feedback);
            sets.push_back("target.type=" + std::string(to_string(target)));
            if (target == TargetKind::recorded)
              sets.push_back("target.file=" + test::source_path("scenarios/examples/tracks/survey_boat.csv"));
            for (std::size_t b = 0; b < kBarrierCount; ++b)
              if ((chosen == kBarrierCount || b == chosen) && !needs_team(kBarrierKinds[b]))
                enable(sets, kBarrierKinds[b], soft);
            const std::string label = std::string(to_string(vehicle)) + ", target " + to_string(target) + ", " +
                                      (chosen == kBarrierCount ? std::string("every barrier")
                                                               : std::string(to_string(kBarrierKinds[chosen]))) +
                                      (soft ? ", soft" : ", hard") + ", " + to_string(feedback) + " feedback";
            check_combination(sets, label, tally);
            ++combinations;
          }
        }
      }
    }
  }
  // What it covered, for the log (the counts move when parts are registered).
  WARN(combinations << " combinations: " << tally.finished << " finished, " << tally.failed << " failed with a reason, "
                    << tally.refused << " refused");
  CHECK(tally.finished > 0);
}

TEST_CASE("every vehicle with every barrier from the singular starts, on the target or a hair from it",
          "[combinations][barriers][closed_loop][contract]") {
  test::Tally tally;
  for (const VehicleKind vehicle : kVehicleKinds) {
    for (const char* start : {"[0, 0]", "[1e-9, 0]", "[0, 1e-300]"}) {
      for (const FeedbackKind feedback : {FeedbackKind::state, FeedbackKind::output}) {
        for (const bool soft : {false, true}) {
          std::vector<std::string> sets = base_sets(vehicle, feedback);
          sets.push_back(std::string("initial.relative_position=") + start);
          for (const BarrierKind b : kBarrierKinds)
            if (!needs_team(b)) enable(sets, b, soft);
          check_combination(sets,
                            std::string(to_string(vehicle)) + " from " + start + ", " + to_string(feedback) +
                                (soft ? " feedback, soft" : " feedback, hard"),
                            tally);
          // The plain loop too, barriers off: the estimator and the nominal controller alone.
          std::vector<std::string> plain = base_sets(vehicle, feedback);
          plain[1] = "filter.type=none";
          plain.push_back(std::string("initial.relative_position=") + start);
          check_combination(plain, std::string(to_string(vehicle)) + " from " + start + ", no filter", tally);
        }
      }
    }
  }
  WARN("singular starts: " << tally.finished << " finished, " << tally.failed << " failed with a reason, "
                           << tally.refused << " refused");
}
