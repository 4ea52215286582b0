// The benchmark's integrator floor (sim/integration_floor.hpp) integrates exactly what the run
// integrated: the same plant, inputs and CVODE calls give the run's own trajectory to the bit.
// A floor that integrated something else (another tolerance, a missed re-initialisation, an
// input off by one sample) would not be the floor of that run.

#include <catch2/catch.hpp>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/integration_floor.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("the integrator floor reproduces the run's trajectory bit for bit", "[floor]") {
  for (const char* path : {"scenarios/paper/table1/output_cbf.yaml", "scenarios/paper/table2/output_cbf.yaml"}) {
    INFO(path);
    Scenario sc = io::load_scenario(test::source_path(path));
    sc.simulation.duration = 20.0;
    const RunRecord r = run_closed_loop(sc);
    std::vector<Eigen::VectorXd> inputs;
    for (std::size_t k = 0; k + 1 < r.samples.size(); ++k) inputs.push_back(r.samples[k].u);
    const FloorResult f = integrate_recorded_inputs(sc, r.samples.front().true_state, inputs);
    CHECK(f.seconds > 0.0);
    CHECK(f.integrator.steps == r.integrator.steps);
    CHECK(f.integrator.events == r.integrator.events);
    REQUIRE(f.final_state.size() == r.samples.back().true_state.size());
    for (Eigen::Index i = 0; i < f.final_state.size(); ++i) CHECK(f.final_state[i] == r.samples.back().true_state[i]);
  }
}
