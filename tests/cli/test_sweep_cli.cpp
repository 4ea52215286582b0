// obs_track sweep and collect as a user runs them: outputs, reproducibility of one run alone,
// independence of -j and of sharding, a real SIGKILL and resume, the directory lock, failed
// runs, and bad input. Runs are short (simulation.duration via set) to keep this fast.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "obs_track/sim/metrics.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/sweep/directory_lock.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

// A sweep file in `dir` over the unicycle's output-feedback cases.
fs::path sweep_file(const fs::path& dir, const std::string& seeds, double duration, const std::string& extra = "") {
  fs::create_directories(dir);
  const fs::path p = dir / "sweep.yaml";
  std::ofstream(p) << "sweep_version: 1\n"
                   << "base: " << obs_track::test::source_path("scenarios/paper/table1/output_nocbf.yaml") << "\n"
                   << "seeds: " << seeds << "\ntimeseries: false\n"
                   << "set: {simulation.duration: " << duration << "}\n"
                   << "axes:\n  - filter.type: [none, cbf]\n"
                   << extra;
  return p;
}

// A CSV text without the named column (fields re-joined unquoted: for comparisons only).
std::string without_column(const std::string& csv, const std::string& name) {
  std::string out;
  std::size_t column = std::string::npos;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f = obs_track::sweep::split_csv_line(line);
    if (column == std::string::npos) column = static_cast<std::size_t>(std::find(f.begin(), f.end(), name) - f.begin());
    REQUIRE(column < f.size());
    f.erase(f.begin() + static_cast<long>(column));
    for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
    out += "\n";
  }
  return out;
}

// runs.csv without its clock-dependent columns (metrics.hpp marks them).
std::string without_wall_time(std::string csv) {
  for (const obs_track::MetricColumn& c : obs_track::metric_columns())
    if (c.clock_dependent()) csv = without_column(csv, c.name);
  return csv;
}

std::size_t count_results(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (fs::exists(e.path() / "result.csv")) ++n;
  return n;
}

}  // namespace

TEST_CASE("sweep writes one directory per run, runs.csv and aggregate.csv, and a run reproduces alone", "[sweep_cli]") {
  const fs::path dir = scratch("basic");
  const fs::path file = sweep_file(dir, "1-3", 20, "  - noise.range_std: [0.1, 0.3]\n");
  const CliResult r = cli("sweep " + file.string() + " -o " + (dir / "out").string() + " -j 2");
  REQUIRE(r.code == 0);
  const std::string runs = slurp(dir / "out" / "runs.csv");
  CHECK(runs.rfind("run,name,status,error,filter.type,noise.range_std,replicate,scenario,vehicle,", 0) == 0);
  CHECK(std::count(runs.begin(), runs.end(), '\n') == 13);
  const std::string aggregate = slurp(dir / "out" / "aggregate.csv");
  CHECK(aggregate.rfind("group,filter.type,noise.range_std,runs,ok,failed,est_err_max_m_mean,est_err_max_m_std,"
                        "est_err_max_m_ci95_lo,est_err_max_m_ci95_hi,est_err_max_m_min,est_err_max_m_max,", 0) == 0);
  CHECK(aggregate.find("\n3,cbf,0.3,3,3,0,") != std::string::npos);

  // Run 11 again by itself from its resolved scenario: the same summary row but for the clock.
  const fs::path run_dir = dir / "out" / "0011_type=cbf_range_std=0.3_seed=3";
  REQUIRE(fs::exists(run_dir / "scenario.yaml"));
  REQUIRE(cli("run " + (run_dir / "scenario.yaml").string() + " -o " + (dir / "alone").string()).code == 0);
  auto metrics_of = [](const std::string& summary_csv) {
    return without_wall_time(without_column(summary_csv, "scenario"));  // the path differs
  };
  CHECK(metrics_of(slurp(dir / "alone" / "summary.csv")) == metrics_of(slurp(run_dir / "summary.csv")));
  // result.csv: the header, the run's row (as in runs.csv), its scenario hash.
  const std::string result = slurp(run_dir / "result.csv");
  const std::size_t row_start = result.find('\n') + 1;
  CHECK(runs.find(result.substr(row_start, result.find('\n', row_start) + 1 - row_start)) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("runs.csv does not depend on -j or on sharding", "[sweep_cli]") {
  const fs::path dir = scratch("shards");
  const fs::path file = sweep_file(dir, "1-5", 10);
  REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "j1").string() + " -j 1").code == 0);
  REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "j2").string() + " -j 2").code == 0);
  const std::string j1 = without_wall_time(slurp(dir / "j1" / "runs.csv"));
  CHECK(j1 == without_wall_time(slurp(dir / "j2" / "runs.csv")));
  CHECK(std::count(j1.begin(), j1.end(), '\n') == 11);

  // Three shards, run one after another in any order, then collected.
  for (const char* shard : {"3/3", "1/3"}) {
    const CliResult r = cli("sweep " + file.string() + " -o " + (dir / "sh").string() + " --shard " + shard);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("obs_track collect") != std::string::npos);
    CHECK(!fs::exists(dir / "sh" / "runs.csv"));  // tables are collect's job
  }
  const CliResult partial = cli("collect " + (dir / "sh").string());
  CHECK(partial.code == 3);
  CHECK(partial.err.find("have no result yet") != std::string::npos);
  CHECK(slurp(dir / "sh" / "runs.csv").find(",missing,") != std::string::npos);
  REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "sh").string() + " --shard 2/3").code == 0);
  REQUIRE(cli("collect " + (dir / "sh").string()).code == 0);
  CHECK(without_wall_time(slurp(dir / "sh" / "runs.csv")) == j1);
  CHECK(slurp(dir / "sh" / "aggregate.csv").find("0,none,5,5,0,") != std::string::npos);

  // The Slurm job array's tasks, as Slurm starts them (scripts/sweep-slurm.sh in its task mode;
  // sbatch itself is not tested here).
  for (int task = 1; task <= 2; ++task) {
    const std::string env = "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " SLURM_CPUS_PER_TASK=2 OBS_TRACK='" +
                            OBS_TRACK_CLI + "' ";
    const std::string cmd = "cd '" + std::string(OBS_TRACK_SOURCE_DIR) + "' && " + env + "scripts/sweep-slurm.sh " +
                            file.string() + " " + (dir / "slurm").string() + " 2 >/dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
  }
  REQUIRE(cli("collect " + (dir / "slurm").string()).code == 0);
  CHECK(without_wall_time(slurp(dir / "slurm" / "runs.csv")) == j1);
  fs::remove_all(dir);
}

TEST_CASE("sweep --dry-run counts the runs and writes nothing", "[sweep_cli]") {
  const fs::path dir = scratch("dry");
  const fs::path file = sweep_file(dir, "1-4", 10, "  - noise.range_std: [0.1, 0.2, 0.3]\n");
  const CliResult r = cli("sweep " + file.string() + " -o " + (dir / "out").string() + " --dry-run");
  CHECK(r.code == 0);
  CHECK(r.out.find("24 runs (6 grid points x 4 seeds), 0 already finished") != std::string::npos);
  CHECK(!fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("a sweep too large, or with a run too long, is refused up front unless --force", "[sweep_cli]") {
  const fs::path dir = scratch("limits");
  // 2 x 200000 runs of 1251 samples: 5e8 samples, above the 2e8 per command.
  const fs::path big = sweep_file(dir, "1-200000", 250);
  const CliResult r = cli("sweep " + big.string() + " -o " + (dir / "out").string());
  CHECK(r.code == 2);
  CHECK(r.err.find("above the limit of 2e+08 samples per command") != std::string::npos);
  CHECK(r.err.find("--force") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(!fs::exists(dir / "out"));
  CHECK(cli("sweep " + big.string() + " -o " + (dir / "out").string() + " --dry-run --force").code == 0);
  // One run longer than 1e6 samples: the scenario limit, lifted by --force as well.
  const fs::path long_run = sweep_file(dir, "1", 1e6);
  const CliResult l = cli("sweep " + long_run.string() + " -o " + (dir / "out").string() + " --dry-run");
  CHECK(l.code == 2);
  CHECK(l.err.find("simulation.duration") != std::string::npos);
  CHECK(cli("sweep " + long_run.string() + " -o " + (dir / "out").string() + " --dry-run --force").code == 0);
  fs::remove_all(dir);
}

TEST_CASE("a sweep killed with SIGKILL leaves no incomplete result and resumes what was unfinished", "[sweep_cli]") {
  const fs::path dir = scratch("kill");
  // 200 runs of about 13 ms each: a wide window for the kill even when the machine is busy.
  const fs::path file = sweep_file(dir, "1-100", 100);
  REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "whole").string()).code == 0);

  const fs::path out = dir / "killed";
  const std::string cli_path = OBS_TRACK_CLI, sweep_arg = file.string(), out_arg = out.string();
  std::vector<char*> argv{const_cast<char*>(cli_path.c_str()), const_cast<char*>("sweep"),
                          const_cast<char*>(sweep_arg.c_str()), const_cast<char*>("-o"),
                          const_cast<char*>(out_arg.c_str()), const_cast<char*>("-j"), const_cast<char*>("2"), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, cli_path.c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  // Kill it once some runs are finished, and well before the end.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (count_results(out) < 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFSIGNALED(status));

  // Every result file with its final name is whole; no tables were written yet.
  const std::size_t finished = count_results(out);
  INFO("finished before the kill: " << finished);
  CHECK(finished >= 10);
  CHECK(finished < 200);
  CHECK(!fs::exists(out / "runs.csv"));
  std::map<fs::path, fs::file_time_type> stamps;
  for (const auto& e : fs::directory_iterator(out)) {
    if (!fs::exists(e.path() / "result.csv")) continue;
    const std::string text = slurp(e.path() / "result.csv");
    CHECK(std::count(text.begin(), text.end(), '\n') == 3);  // header, row, scenario hash
    CHECK(text.find(",ok,") != std::string::npos);
    CHECK(fs::exists(e.path() / "summary.csv"));
    stamps[e.path()] = fs::last_write_time(e.path() / "result.csv");
  }

  // The rerun (the lock died with the process) redoes only the unfinished runs.
  const CliResult again = cli("sweep " + file.string() + " -o " + out.string());
  REQUIRE(again.code == 0);
  CHECK(again.err.find("200/200 runs") != std::string::npos);
  for (const auto& [path, stamp] : stamps) CHECK(fs::last_write_time(path / "result.csv") == stamp);
  CHECK(without_wall_time(slurp(out / "runs.csv")) == without_wall_time(slurp(dir / "whole" / "runs.csv")));
  CHECK(slurp(out / "aggregate.csv").substr(0, 200) == slurp(dir / "whole" / "aggregate.csv").substr(0, 200));
  // No temporaries left behind.
  for (const auto& e : fs::recursive_directory_iterator(out)) CHECK(e.path().extension() != ".tmp");
  fs::remove_all(dir);
}

TEST_CASE("a second sweep on a directory in use is refused by its lock", "[sweep_cli]") {
  const fs::path dir = scratch("lock");
  const fs::path file = sweep_file(dir, "1-2", 10);
  {
    // This process holds the lock, as a running sweep would.
    const auto lock = obs_track::sweep::DirectoryLock::acquire(dir / "out", std::nullopt);
    const CliResult r = cli("sweep " + file.string() + " -o " + (dir / "out").string());
    CHECK(r.code == 1);
    CHECK(r.err.find("in use by another obs_track sweep or collect (pid " + std::to_string(::getpid())) !=
          std::string::npos);
    CHECK(cli("collect " + (dir / "out").string()).code == 2);  // no plan.csv yet: not a sweep directory
    CHECK(!fs::exists(dir / "out" / "plan.csv"));
  }
  {
    // A running shard lets other shards in but not a whole sweep, nor the same shard twice.
    const auto lock = obs_track::sweep::DirectoryLock::acquire(dir / "out", obs_track::sweep::Shard{1, 2});
    CHECK(cli("sweep " + file.string() + " -o " + (dir / "out").string()).code == 1);
    const CliResult same = cli("sweep " + file.string() + " -o " + (dir / "out").string() + " --shard 1/2");
    CHECK(same.code == 1);
    CHECK(same.err.find("shard 1/2 is already running") != std::string::npos);
    CHECK(cli("sweep " + file.string() + " -o " + (dir / "out").string() + " --shard 2/2").code == 0);
  }
  // Released: the lock file stays but holds no lock.
  CHECK(cli("sweep " + file.string() + " -o " + (dir / "out").string()).code == 0);
  fs::remove_all(dir);
}

TEST_CASE("a failed run is recorded with its error and the others go on", "[sweep_cli]") {
  const fs::path dir = scratch("fail");
  const fs::path file =
      sweep_file(dir, "1-2", 10, "  - integrator.max_steps: [20000, 1]\n");
  // One step per sample at these tolerances cannot get anywhere: CVODE gives up at t = 0.
  const CliResult r = cli("sweep " + file.string() + " -o " + (dir / "out").string() +
                          " --set integrator.rtol=1e-13 --set integrator.atol=1e-15");
  CHECK(r.code == 3);
  const std::string runs = slurp(dir / "out" / "runs.csv");
  CHECK(std::count(runs.begin(), runs.end(), '\n') == 9);
  CHECK(std::count(runs.begin(), runs.end(), ',') > 0);
  std::istringstream in(runs);
  std::string line;
  std::getline(in, line);
  int ok = 0, failed = 0;
  while (std::getline(in, line)) {
    const auto f = obs_track::sweep::split_csv_line(line);
    if (f[2] == "ok") ++ok;
    if (f[2] == "failed") {
      ++failed;
      CHECK(f[3].find("integrator failure") != std::string::npos);
      CHECK(f[5] == "1");
    }
  }
  CHECK(ok == 4);
  CHECK(failed == 4);
  CHECK(slurp(dir / "out" / "aggregate.csv").find(",2,0,2,") != std::string::npos);  // a group of 2 failed
  // Failed runs are finished: a rerun does not redo them.
  const CliResult again = cli("sweep " + file.string() + " -o " + (dir / "out").string() +
                              " --set integrator.rtol=1e-13 --set integrator.atol=1e-15");
  CHECK(again.code == 3);
  CHECK(again.err.find("8/8 runs, 0 failed") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("sweep bad input exits 2 with one-line errors and writes nothing", "[sweep_cli]") {
  const fs::path dir = scratch("bad");
  const fs::path file = sweep_file(dir, "1-2", 10);
  std::ofstream(dir / "typo.yaml") << "sweep_version: 1\nbase: x.yaml\nseeds: 1-2\naxis: []\n";
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"sweep " + (dir / "typo.yaml").string() + " -o " + (dir / "out").string(), "typo.yaml:4:1: unknown key 'axis'"},
      {"sweep " + (dir / "none.yaml").string() + " -o " + (dir / "out").string(), "cannot read the sweep file"},
      {"sweep " + file.string() + " -o " + (dir / "out").string() + " --shard 0/2", "--shard 0/2: expected I/N"},
      {"sweep " + file.string() + " -o " + (dir / "out").string() + " --shard 1", "--shard 1: expected I/N"},
      {"sweep " + file.string() + " -o " + (dir / "out").string() + " --set filter.type=cbf", "varied by the sweep"},
      {"sweep " + file.string() + " -o " + (dir / "out").string() + " --set simulation.dt=0", "simulation.dt"},
      {"sweep " + file.string() + " -o " + (dir / "out").string() + " -j -1", "-j -1: expected a number of threads"},
      {"collect " + (dir / "nothing").string(), "no plan.csv"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const CliResult r = cli(c.args);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(!fs::exists(dir / "out"));
  }
  // The same directory for another sweep.
  REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "out").string()).code == 0);
  const CliResult other = cli("sweep " + file.string() + " -o " + (dir / "out").string() + " --set simulation.duration=20");
  CHECK(other.code == 2);
  CHECK(other.err.find("holds the runs of a different sweep") != std::string::npos);
  fs::remove_all(dir);
}

// The figures of a sweep and of its runs (python3 -m obs_track.plot): python/tests/test_plot.py.

TEST_CASE("sweep and collect have help", "[sweep_cli]") {
  for (const char* sub : {"sweep", "collect"}) {
    const CliResult r = cli(std::string(sub) + " --help");
    CHECK(r.code == 0);
    CHECK(r.out.find("Usage") != std::string::npos);
  }
}
