// The ROV's scenarios (scenarios/rov/) through the schema and the executable: the four cases
// load as the ROV's defaults with their feedback and filter, run end to end reproducibly, the
// barrier acts in the CBF cases; the ROV's keys are its own.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "obs_track/control/barriers/det_op_barrier_params.hpp"
#include "obs_track/vehicles/rov/rov_part.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

TEST_CASE("ROV: the four scenarios load as the ROV's defaults with their feedback and filter", "[rov][io]") {
  struct Case {
    const char* stem;
    obs_track::FeedbackKind feedback;
    obs_track::FilterKind filter;
  };
  for (const Case& c : {Case{"state_nocbf", obs_track::FeedbackKind::state, obs_track::FilterKind::none},
                        Case{"output_nocbf", obs_track::FeedbackKind::output, obs_track::FilterKind::none},
                        Case{"state_cbf", obs_track::FeedbackKind::state, obs_track::FilterKind::cbf},
                        Case{"output_cbf", obs_track::FeedbackKind::output, obs_track::FilterKind::cbf}}) {
    INFO(c.stem);
    const obs_track::Scenario s =
        obs_track::io::load_scenario(obs_track::test::source_path(std::string("scenarios/rov/") + c.stem + ".yaml"));
    CHECK(s.vehicle == obs_track::VehicleKind::rov);
    CHECK(s.filter == c.filter);
    CHECK(s.feedback == c.feedback);
    CHECK(s.nominal == obs_track::NominalKind::one_step_mpc);
    CHECK(obs_track::spec_of<obs_track::RovPart>(s) == obs_track::RovSpec{});
    if (c.filter == obs_track::FilterKind::cbf) CHECK(s.cbf.barriers.of<obs_track::DetOpBarrierParams>().enabled);
  }
}

TEST_CASE("ROV: the CBF-off cases run end to end, byte-identical on repeat and from their resolved scenario",
          "[rov][cli]") {
  for (const char* stem : {"state_nocbf", "output_nocbf"}) {
    INFO(stem);
    const std::string scenario = std::string("scenarios/rov/") + stem + ".yaml";
    const fs::path a = scratch("rov_a"), b = scratch("rov_b"), c = scratch("rov_c");
    REQUIRE(cli("run " + scenario + " -o " + a.string() + " --set simulation.duration=20").code == 0);
    REQUIRE(cli("run " + scenario + " -o " + b.string() + " --set simulation.duration=20").code == 0);
    const std::string series = slurp(a / "timeseries.csv");
    CHECK(series == slurp(b / "timeseries.csv"));
    // The ROV's own columns: its state, inputs and measurements.
    for (const char* column : {",w,", ",r,", ",u_cmd_nom,", ",r_cmd,", ",meas_depth,", ",meas_u,", ",est_u,"}) {
      INFO(column);
      CHECK((series.substr(0, series.find('\n')) + ",").find(column) != std::string::npos);
    }
    CHECK(slurp(a / "summary.csv").find(",rov,one_step_mpc,none,") != std::string::npos);
    REQUIRE(cli("run " + (a / "scenario.yaml").string() + " -o " + c.string()).code == 0);
    CHECK(slurp(c / "timeseries.csv") == series);
    for (const fs::path& p : {a, b, c}) fs::remove_all(p);
  }
}

TEST_CASE("ROV: the CBF cases run with the barriers written once, and the barrier acts", "[rov][cli]") {
  for (const char* stem : {"state_cbf", "output_cbf"}) {
    INFO(stem);
    const std::string scenario = std::string("scenarios/rov/") + stem + ".yaml";
    const fs::path a = scratch("rov_cbf");
    REQUIRE(cli("run " + scenario + " -o " + a.string() + " --set simulation.duration=40").code == 0);
    const std::string series = slurp(a / "timeseries.csv");
    CHECK(series.find(",active,") != std::string::npos);
    CHECK(slurp(a / "summary.csv").find(",rov,one_step_mpc,cbf,") != std::string::npos);
    fs::remove_all(a);
  }
}

TEST_CASE("ROV: the EKF's estimated surge and sway reach the controllers under output feedback", "[rov][cli]") {
  // ekf.velocity_feedback: estimated puts the EKF's u, v in the controllers' state instead of the
  // DVL's (Estimator::controller_state): the same noise, a different run; state feedback ignores it.
  const fs::path a = scratch("rov_vel_measured"), b = scratch("rov_vel_estimated"), c = scratch("rov_vel_state");
  const std::string shorter = " --set simulation.duration=40";
  REQUIRE(cli("run scenarios/rov/output_nocbf.yaml -o " + a.string() + shorter).code == 0);
  REQUIRE(cli("run scenarios/rov/output_nocbf.yaml -o " + b.string() + shorter + " --set ekf.velocity_feedback=estimated")
              .code == 0);
  CHECK(slurp(a / "timeseries.csv") != slurp(b / "timeseries.csv"));
  CHECK(slurp(b / "scenario.yaml").find("velocity_feedback: estimated") != std::string::npos);
  const fs::path d = scratch("rov_vel_state_estimated");
  REQUIRE(cli("run scenarios/rov/state_nocbf.yaml -o " + c.string() + shorter).code == 0);
  REQUIRE(cli("run scenarios/rov/state_nocbf.yaml -o " + d.string() + shorter + " --set ekf.velocity_feedback=estimated")
              .code == 0);
  CHECK(slurp(c / "timeseries.csv") == slurp(d / "timeseries.csv"));
  for (const fs::path& p : {a, b, c, d}) fs::remove_all(p);
}

TEST_CASE("ROV: its keys are its own, and other vehicles' keys are not", "[rov][io]") {
  const fs::path out = scratch("rov_keys");
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      // A ROV key under the unicycle, an AUV key and the observability MPC under the ROV.
      {"run scenarios/paper/table1/state_nocbf.yaml --set vehicle.sway_max=0.2", "sway_max"},
      {"run scenarios/rov/state_nocbf.yaml --set vehicle.heave_rate_max=0.2", "heave_rate_max"},
      {"run scenarios/rov/state_nocbf.yaml --set controller.nominal=observability_mpc", "controller.nominal"},
      {"run scenarios/rov/state_nocbf.yaml --set initial.speed=1.5", "surge_max"},
      {"run scenarios/rov/state_nocbf.yaml --set noise.velocity_std=0", "measurement_std"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const CliResult r = cli(c.args + " -o " + out.string());
    CHECK(r.code == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(!fs::exists(out));
  }
}
