// The max_range barrier in the closed loop: under state feedback on every registered vehicle,
// over 20 seeds, the true range never exceeds the bound, where without the barrier the same
// runs leave it.

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/max_range_barrier_params.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/vehicle_facts.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

double largest_range(const RunRecord& record) {
  double r = 0.0;
  for (const SampleRecord& s : record.samples) r = std::max(r, s.true_range);
  return r;
}

}  // namespace

TEST_CASE("max_range: under state feedback on every vehicle the true range never exceeds the bound",
          "[barriers][closed_loop][max_range]") {
  for (const VehicleKind kind : kVehicleKinds) {
    // A vehicle commanded in velocity has no barrier (control/barriers/barrier_part.hpp).
    if (!facts_of(kind).capabilities.acceleration_input) continue;
    DYNAMIC_SECTION("vehicle " << to_string(kind)) {
      // The vehicle's own scenario with the paper's barrier, state feedback, started close to the
      // target so that the bound can hold from the first sample.
      Scenario free = default_scenario(kind);
      free.feedback = FeedbackKind::state;
      free.filter = FilterKind::cbf;
      free.initial.relative_position = {0.3, 0.0};
      free.simulation.duration = 60.0;
      // The bound: the farthest the free run of seed 1 strays, which the free runs of other seeds
      // exceed (the barrier binds there); a vehicle that never strays beyond its start gets a
      // bound 0.2 m beyond it (the barrier is then checked, but does not bind). Tighter bounds
      // are not always feasible for this barrier, which does not see the input limits
      // (docs/model/barriers.md, "max_range": at 90 % of the unicycle's excursion, 3 of 20 seeds
      // left the bound).
      const RunRecord first = run_closed_loop(free);
      REQUIRE(!first.samples.empty());
      const double start = first.samples.front().true_range, farthest = largest_range(first);
      INFO("start " << start << " m, farthest without the bound " << farthest << " m");
      const bool strays = farthest > start + 0.05;
      const double bound = strays ? farthest : start + 0.2;
      Scenario bounded = free;
      bounded.cbf.barriers.of<MaxRangeBarrierParams>().enabled = true;
      bounded.cbf.barriers.of<MaxRangeBarrierParams>().distance = bound;
      std::vector<Scenario> runs;
      int free_beyond = 0;  // seeds whose free run leaves the bound
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        Scenario f = free;
        f.noise.seed = seed;
        free_beyond += largest_range(run_closed_loop(f)) > bound ? 1 : 0;
        runs.push_back(bounded);
        runs.back().noise.seed = seed;
      }
      const std::vector<BatchOutcome> out = run_batch(runs, 0);
      for (std::size_t i = 0; i < runs.size(); ++i) {
        INFO("seed " << runs[i].noise.seed << ", bound " << bound << " m");
        REQUIRE(out[i].metrics.has_value());
        const RunMetrics& m = *out[i].metrics;
        CHECK(m.range_above_bound_steps == 0);
        CHECK(m.barrier(BarrierKind::max_range).min >= 0.0);
        CHECK(m.barrier(BarrierKind::max_range).left_set_steps == 0);
        CHECK(std::isnan(m.range_below_bound_steps));  // no lower bound
      }
      WARN("vehicle " << to_string(kind) << ": bound " << bound << " m; without the barrier the range leaves it in "
                      << free_beyond << " of 20 seeds");
    }
  }
}

TEST_CASE("max_range: a bound that leaves no band beside a lower bound is refused at its distance", "[barriers][keys]") {
  const std::string head = "schema_version: 1\nfilter:\n  type: cbf\n  barriers:\n";
  // min_range's 0.5 + 0.03 against max_range's 0.5 - 0.03: no range satisfies both.
  const std::string empty = head + "    min_range: {enabled: true, distance: 0.5}\n    max_range: {enabled: true, distance: 0.5}\n";
  try {
    (void)obs_track::io::load_scenario_text(empty, "band.yaml");
    FAIL("no band accepted");
  } catch (const obs_track::io::ScenarioError& e) {
    const std::string what = e.what();
    CHECK(what.find("filter.barriers.max_range.distance") != std::string::npos);
    CHECK(what.find("no range could satisfy both bounds") != std::string::npos);
  }
  // A buffer as wide as the bound.
  try {
    (void)obs_track::io::load_scenario_text(head + "    max_range: {enabled: true, distance: 0.5, buffer: 0.5}\n", "buffer.yaml");
    FAIL("buffer accepted");
  } catch (const obs_track::io::ScenarioError& e) {
    CHECK(std::string(e.what()).find("filter.barriers.max_range.buffer") != std::string::npos);
  }
  // A band is accepted.
  CHECK_NOTHROW(obs_track::io::load_scenario_text(
      head + "    min_range: {enabled: true, distance: 0.5}\n    max_range: {enabled: true, distance: 2.0}\n", "ok.yaml"));
}
