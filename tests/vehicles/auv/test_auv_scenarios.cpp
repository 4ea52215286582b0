// The AUV's scenarios (scenarios/auv/) through the schema and the executable: the CBF-off cases
// load and run end to end, reproducibly; the CBF-on cases run with the barriers written once
// on the vehicle's relative motion; the AUV's keys are its own.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/vehicles/auv/auv_part.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

TEST_CASE("AUV: the CBF-off scenarios load as the AUV's defaults with their feedback", "[auv][io]") {
  for (const auto& [stem, feedback] : {std::pair{"state_nocbf", obs_track::FeedbackKind::state},
                                       std::pair{"output_nocbf", obs_track::FeedbackKind::output}}) {
    INFO(stem);
    const obs_track::Scenario s =
        obs_track::io::load_scenario(obs_track::test::source_path(std::string("scenarios/auv/") + stem + ".yaml"));
    CHECK(s.vehicle == obs_track::VehicleKind::auv);
    CHECK(s.filter == obs_track::FilterKind::none);
    CHECK(s.feedback == feedback);
    CHECK(s.nominal == obs_track::NominalKind::one_step_mpc);
    CHECK(obs_track::spec_of<obs_track::AuvPart>(s) == obs_track::AuvSpec{});
  }
}

TEST_CASE("AUV: the CBF-off cases run end to end, byte-identical on repeat and from their resolved scenario",
          "[auv][cli]") {
  for (const char* stem : {"state_nocbf", "output_nocbf"}) {
    INFO(stem);
    const std::string scenario = std::string("scenarios/auv/") + stem + ".yaml";
    const fs::path a = scratch("auv_a"), b = scratch("auv_b"), c = scratch("auv_c");
    REQUIRE(cli("run " + scenario + " -o " + a.string() + " --set simulation.duration=20").code == 0);
    REQUIRE(cli("run " + scenario + " -o " + b.string() + " --set simulation.duration=20").code == 0);
    const std::string series = slurp(a / "timeseries.csv");
    CHECK(series == slurp(b / "timeseries.csv"));
    // The AUV's own columns: its state, inputs and measurements.
    for (const char* column : {",z,", ",w_nom,", ",meas_depth,"}) {
      INFO(column);
      CHECK((series.substr(0, series.find('\n')) + ",").find(column) != std::string::npos);
    }
    CHECK(slurp(a / "summary.csv").find(",auv,one_step_mpc,none,") != std::string::npos);
    REQUIRE(cli("run " + (a / "scenario.yaml").string() + " -o " + c.string()).code == 0);
    CHECK(slurp(c / "timeseries.csv") == series);
    for (const fs::path& p : {a, b, c}) fs::remove_all(p);
  }
}

TEST_CASE("AUV: the CBF cases run with the barriers written once, and the barrier acts", "[auv][cli]") {
  for (const char* stem : {"state_cbf", "output_cbf"}) {
    INFO(stem);
    const std::string scenario = std::string("scenarios/auv/") + stem + ".yaml";
    const fs::path a = scratch("auv_cbf");
    REQUIRE(cli("run " + scenario + " -o " + a.string() + " --set simulation.duration=40").code == 0);
    const std::string series = slurp(a / "timeseries.csv");
    // The filter changes the nominal input on some samples (the det_op barrier binds).
    CHECK(series.find(",active,") != std::string::npos);
    CHECK(slurp(a / "summary.csv").find(",auv,one_step_mpc,cbf,") != std::string::npos);
    fs::remove_all(a);
  }
}

TEST_CASE("AUV: its keys are its own, and other vehicles' keys are not", "[auv][io]") {
  const fs::path out = scratch("auv_keys");
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      // An AUV key under the unicycle, a glider key and the observability MPC under the AUV.
      {"run scenarios/paper/table1/state_nocbf.yaml --set vehicle.heave_rate_max=0.2", "heave_rate_max"},
      {"run scenarios/auv/state_nocbf.yaml --set initial.trim_m0=0.03", "trim_m0"},
      {"run scenarios/auv/state_nocbf.yaml --set controller.nominal=observability_mpc", "controller.nominal"},
      {"run scenarios/auv/state_nocbf.yaml --set initial.speed=0.6", "speed_max"},
      {"run scenarios/auv/state_nocbf.yaml --set noise.depth_std=0", "measurement_std"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const CliResult r = cli(c.args + " -o " + out.string());
    CHECK(r.code == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(!fs::exists(out));
  }
}
