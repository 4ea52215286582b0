// Absurd input is refused up front, with the limit and how to lift it; --force (LimitPolicy::lift)
// lifts every limit; the paper's scenarios are far inside them.

#include <catch2/catch.hpp>

#include "child_process.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario_limits.hpp"
#include "test_support.hpp"

using Catch::Matchers::Contains;
using obs_track::LimitPolicy;
using obs_track::io::validate_scenario_text;

namespace {

const std::string kHeader = "schema_version: 1\n";

std::string only_problem(const std::string& yaml) {
  const std::vector<std::string> problems = validate_scenario_text(kHeader + yaml, "x.yaml");
  REQUIRE(problems.size() == 1);
  return problems.front();
}

}  // namespace

TEST_CASE("each limit refuses with the key, the amount, the limit and --force", "[io][limits]") {
  struct Case {
    std::string yaml, expected;
  };
  const std::vector<Case> cases = {
      {"simulation: {duration: 1e7}\n",
       "x.yaml:2:24: simulation.duration: 5e+07 samples (duration 1e+07 s / dt 0.2 s) is above the limit of 1e+06"},
      {"simulation: {dt: 0.00002}\n",  // the default duration with a tiny step: the step is to blame
       "x.yaml:2:18: simulation.dt: 1.25e+07 samples (duration 250 s / dt 2e-05 s) is above the limit of 1e+06"},
      {"integrator: {max_steps: 2000000}\n", "x.yaml:2:25: integrator.max_steps: 2000000 steps is above the limit of 1e+06"},
      {"controller: {observability_mpc: {horizon: 51}}\n",
       "x.yaml:2:43: controller.observability_mpc.horizon: a horizon of 51 steps is above the limit of 50"},
      {"controller: {observability_mpc: {max_evaluations: 100001}}\n",
       "controller.observability_mpc.max_evaluations: 100001 evaluations is above the limit of 100000"},
      {"controller: {one_step_mpc: {turn_rate_grid: 100002}}\n",
       "controller.one_step_mpc.turn_rate_grid: 100002 grid points is above the limit of 100001"},
      {"vehicle: {type: glider}\ncontroller: {observability_mpc: {prediction_step: 1e-5}}\n",
       "controller.observability_mpc.prediction_step: 100000 RK4 steps per second is above the limit of 10000"},
      {"simulation: {duration: 100000}\nscores: {gramian_window: 401}\n",
       "x.yaml:3:26: scores.gramian_window: 2.005e+08 Gramian terms (a window of 401 samples at each of 500001 samples) "
       "is above the limit of 2e+08 (the empirical Gramian score sums its window at every sample, after the run)"},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const std::string message = only_problem(c.yaml);
    CHECK_THAT(message, Contains(c.expected));
    CHECK_THAT(message, Contains("pass --force to lift the limits"));
    CHECK(validate_scenario_text(kHeader + c.yaml, "x.yaml", {}, LimitPolicy::lift).empty());
  }
}

TEST_CASE("work at a limit is accepted, one sample over it is not", "[io][limits]") {
  // 1e6 samples exactly: t = 0, 0.2, ..., 199999.8 s.
  CHECK(validate_scenario_text(kHeader + "simulation: {duration: 199999.8}\n", "x.yaml").empty());
  CHECK(validate_scenario_text(kHeader + "simulation: {duration: 200000}\n", "x.yaml").size() == 1);
  CHECK(validate_scenario_text(kHeader + "controller: {observability_mpc: {horizon: 50}}\n", "x.yaml").empty());
  // 1e6 samples x 200 = 2e8 Gramian terms exactly.
  CHECK(validate_scenario_text(kHeader + "simulation: {duration: 199999.8}\nscores: {gramian_window: 200}\n", "x.yaml").empty());
  CHECK(validate_scenario_text(kHeader + "simulation: {duration: 199999.8}\nscores: {gramian_window: 201}\n", "x.yaml").size() ==
        1);
}

TEST_CASE("a Gramian window longer than the run costs the whole run, so it is within the limit", "[io][limits]") {
  CHECK(validate_scenario_text(kHeader + "scores: {gramian_window: 2147483647}\n", "x.yaml").empty());
  // The default window is never to blame: a run that is too long names its own key alone.
  const auto problems = validate_scenario_text(kHeader + "simulation: {duration: 1e9}\n", "x.yaml");
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], Contains("simulation.duration"));
}

TEST_CASE("a limit exceeded by an override names the --set argument", "[io][limits]") {
  const auto problems = validate_scenario_text(kHeader, "x.yaml", {"simulation.duration=1e7"});
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], Contains("--set simulation.duration=1e7: simulation.duration: 5e+07 samples"));
}

TEST_CASE("the CLI refuses a run, a table and a bench beyond the limits, and --force lifts them", "[cli][limits]") {
  using obs_track::test::run_cli;
  const std::string scenario = obs_track::test::source_path("scenarios/paper/table1/output_cbf.yaml");
  const std::string err = (std::filesystem::temp_directory_path() / ("obs_track_limits_" + std::to_string(::getpid()))).string();
  const std::string out = err + "_out";

  auto r = run_cli({"run", scenario, "-o", out, "--set", "simulation.duration=1e7"}, err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("above the limit of 1e+06") && Contains("--force"));
  CHECK(!std::filesystem::exists(out));

  r = run_cli({"table", scenario, "--seeds", "1-200000", "-o", out + "/t.csv"}, err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("obs_track table: 200000 runs of each of 1 scenario(s) are 250200000 sample-equivalents "
                             "(the costliest, table1/output_cbf: 1251 samples x 1 per sample), above the limit of "
                             "2e+08 samples per command") && Contains("--force"));
  CHECK(!std::filesystem::exists(out));

  r = run_cli({"bench", scenario, "--runs", "2000", "--set", "simulation.duration=100000"}, err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("obs_track bench:") && Contains("above the limit"));

  r = run_cli({"validate", scenario, "--set", "simulation.duration=1e7"}, err);
  CHECK(r.code == 2);
  r = run_cli({"validate", scenario, "--set", "simulation.duration=1e7", "--force"}, err);
  CHECK(r.code == 0);
  std::filesystem::remove(err);
}

TEST_CASE("the paper's scenarios are far inside the limits", "[io][limits]") {
  for (const char* table : {"table1", "table2", "table2_brisk"}) {
    for (const char* c : {"state_nocbf", "output_nocbf", "state_cbf", "output_cbf"}) {
      const obs_track::Scenario s = obs_track::io::load_scenario(
          obs_track::test::source_path(std::string("scenarios/paper/") + table + "/" + c + ".yaml"));
      const double samples = s.simulation.duration / s.simulation.dt + 1.0;
      CHECK(100 * 400 * samples < obs_track::limits::kMaxSamplesPerCommand);  // 100x a Monte Carlo table
      CHECK(100 * samples < obs_track::limits::kMaxSamplesPerRun);
    }
  }
}
