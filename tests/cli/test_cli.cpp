// The obs_track executable: exit codes, one-line errors, and no output on failure.

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

const std::string kScenario = "scenarios/paper/table1/output_cbf.yaml";

}  // namespace

TEST_CASE("run writes the three result files, byte-identical on repeat", "[cli]") {
  const fs::path a = scratch("run_a"), b = scratch("run_b");
  REQUIRE(cli("run " + kScenario + " -o " + a.string() + " --set simulation.duration=20").code == 0);
  REQUIRE(cli("run " + kScenario + " -o " + b.string() + " --set simulation.duration=20").code == 0);
  for (const char* f : {"timeseries.csv", "summary.csv", "scenario.yaml"}) REQUIRE(fs::exists(a / f));
  CHECK(slurp(a / "timeseries.csv") == slurp(b / "timeseries.csv"));
  CHECK(slurp(a / "summary.csv").rfind("scenario,vehicle,controller,filter,feedback,seed,est_err_max_m,", 0) == 0);

  // The resolved scenario reproduces the run.
  const fs::path c = scratch("run_c");
  REQUIRE(cli("run " + (a / "scenario.yaml").string() + " -o " + c.string()).code == 0);
  CHECK(slurp(c / "timeseries.csv") == slurp(a / "timeseries.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(c);
}

TEST_CASE("the seed option changes the noise and is recorded", "[cli]") {
  const fs::path a = scratch("seed7");
  REQUIRE(cli("run " + kScenario + " -o " + a.string() + " --seed 7 --set simulation.duration=10").code == 0);
  CHECK(slurp(a / "scenario.yaml").find("seed: 7") != std::string::npos);
  CHECK(slurp(a / "summary.csv").find(",output,7,") != std::string::npos);
  fs::remove_all(a);
}

TEST_CASE("bad input exits 2 with a one-line error and writes nothing", "[cli]") {
  const fs::path out = scratch("bad");
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"run no/such/file.yaml -o " + out.string(), "no/such/file.yaml"},
      {"run " + kScenario + " -o " + out.string() + " --set filter.gama=0.3", "did you mean 'gamma'"},
      {"run " + kScenario + " -o " + out.string() + " --set simulation.dt=-0.2", "simulation.dt"},
      {"run " + kScenario + " -o " + out.string() + " --set noise.range_std=.nan", "finite"},
      {"run " + kScenario + " -o " + out.string() + " --set feedback=outptu", "feedback"},
      {"run " + kScenario + " -o " + out.string() + " --seed abc", "seed"},
      {"run " + kScenario, "output"},
      {"table " + kScenario + " --seeds 5-2 -o " + (out / "t.csv").string(), "--seeds"},
      // Refused before the runs, not after them with the table already written.
      {"table " + kScenario + " -o " + (out / "t.csv").string() + " --claims " + (out / "c.csv").string(), "--claims needs"},
      {"frobnicate", "frobnicate"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const CliResult r = cli(c.args);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(!fs::exists(out));
  }
}

TEST_CASE("validate reports every problem of every file", "[cli]") {
  const fs::path dir = scratch("validate");
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "schema_version: 1\nfilter:\n  type: cbf\n  gama: 0.2\nsimulation:\n  dt: 0\n";
  std::ofstream(dir / "b.yaml") << "schema_version: 1\nnoise: {range_std: -1}\n";
  const CliResult r = cli("validate " + (dir / "a.yaml").string() + " " + (dir / "b.yaml").string() + " " + kScenario);
  CHECK(r.code == 2);
  CHECK(r.err.find("a.yaml:4:3") != std::string::npos);  // the unknown key, with line and column
  CHECK(r.err.find("simulation.dt") != std::string::npos);
  CHECK(r.err.find("noise.range_std") != std::string::npos);
  CHECK(r.out.find(kScenario + ": ok") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a failure during a run exits 3, names time and state, writes nothing", "[cli]") {
  const fs::path out = scratch("fail");
  const CliResult r = cli("run " + kScenario + " -o " + out.string() +
                          " --set integrator.max_steps=1 --set integrator.rtol=1e-13 --set integrator.atol=1e-15");
  CHECK(r.code == 3);
  CHECK(r.err.find("t = ") != std::string::npos);
  CHECK(!fs::exists(out));
}

TEST_CASE("help and version", "[cli]") {
  CHECK(cli("--version").out.find("obs_track ") == 0);
  for (const char* sub : {"run", "validate", "table", "bench"}) {
    const CliResult r = cli(std::string(sub) + " --help");
    CHECK(r.code == 0);
    CHECK(r.out.find("Usage") != std::string::npos);
  }
}

TEST_CASE("table writes one row per scenario and the claims", "[cli]") {
  const fs::path dir = scratch("table");
  fs::create_directories(dir);
  const std::string all = "scenarios/paper/table1/state_nocbf.yaml scenarios/paper/table1/output_nocbf.yaml "
                          "scenarios/paper/table1/state_cbf.yaml scenarios/paper/table1/output_cbf.yaml";
  const CliResult r = cli("table " + all + " --seeds 1-2 --set simulation.duration=30 -o " + (dir / "t.csv").string() +
                          " --claims " + (dir / "c.csv").string());
  REQUIRE(r.code == 0);
  const std::string csv = slurp(dir / "t.csv");
  CHECK(csv.rfind("scenario,seeds,est_err_max_m_mean,est_err_max_m_std,est_err_max_m_min,est_err_max_m_max,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);
  CHECK(slurp(dir / "c.csv").rfind("seed,C1,C2,C3,C4,C5\n1,", 0) == 0);
  CHECK(r.out.find("| Feedback type | state | output | state | output |") != std::string::npos);
  CHECK(r.out.find("C4") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("bench --process times the run and the bare-integration program as processes", "[cli][bench]") {
  // A benchmark, not a timing test: the columns and their relations, never a time.
  const CliResult r = cli("bench --process " + kScenario + " --runs 1 --set simulation.duration=10");
  REQUIRE(r.code == 0);
  std::istringstream lines(r.out);
  std::string head, row;
  std::getline(lines, head);
  std::getline(lines, row);
  CHECK(head.find("run_cpu_ms") != std::string::npos);
  CHECK(head.find("floor_cpu_ms") != std::string::npos);
  CHECK(head.find("ratio_bare") != std::string::npos);
  std::istringstream cells(row);
  std::string name;
  int runs = 0;
  double run_cpu = 0, floor_cpu = 0, ratio = 0, ratio_bare = 0;
  cells >> name >> runs >> run_cpu >> floor_cpu >> ratio >> ratio_bare;
  CHECK(name == kScenario);
  CHECK(runs == 1);
  CHECK(run_cpu > 0.0);
  CHECK(floor_cpu > 0.0);
  CHECK(ratio == Approx(run_cpu / floor_cpu).epsilon(1e-2));  // one pair: its ratio is the ratio
  CHECK(ratio_bare >= ratio);                                  // the floor less its reading is cheaper

  // Without the bare-integration program: a located refusal, exit 2.
  const CliResult missing = cli("bench --process " + kScenario + " --runs 1 --floor /no/such/obs_track_floor");
  CHECK(missing.code == 2);
  CHECK(missing.err.find("/no/such/obs_track_floor") != std::string::npos);
}

TEST_CASE("a failure to write standard output is exit 1 for every command", "[cli]") {
  // `> /dev/full`: every write fails with ENOSPC. Before, each command exited 0 with its report lost.
  const fs::path out = scratch("full_out");
  const std::vector<std::string> commands = {
      "keys", "--version", "--help", "run --help", "validate " + kScenario,
      "run " + kScenario + " -o " + out.string() + " --set simulation.duration=2",
      "bench " + kScenario + " --runs 1 --set simulation.duration=2"};
  for (const std::string& c : commands) {
    const fs::path err = scratch("full_err.txt");
    const std::string cmd = "cd '" + std::string(OBS_TRACK_SOURCE_DIR) + "' && '" + OBS_TRACK_CLI + "' " + c +
                            " >/dev/full 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    INFO(c);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(slurp(err).find("obs_track: cannot write standard output") != std::string::npos);
  }
  fs::remove_all(out);
}
