// Hardening, second round, class 6 (sweeps) and class 4 (work limits on the
// product), against the obs_track executable and the planner:
//   --dry-run gives the real sweep's verdict; a result counts only for the run whose scenario
//   hash it carries; axis values a file name or CSV line cannot carry are refused, the rest are
//   quoted everywhere; run names stay one path component; a lock message names live holders;
//   a sweep or run whose product of factors is too much work is refused at once, with the numbers.

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "obs_track/io/lock_file.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sweep/directory_lock.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/io/sweep_file.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

namespace {

const std::string kBase = obs_track::test::source_path("scenarios/paper/table1/output_nocbf.yaml");

fs::path write_sweep(const fs::path& dir, const std::string& name, const std::string& body) {
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << "sweep_version: 1\nbase: " << kBase << "\ntimeseries: false\n" << body;
  return p;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

std::string sweep(const fs::path& file, const fs::path& out, const std::string& extra = "") {
  return "sweep '" + file.string() + "' -o '" + out.string() + "'" + extra;
}

}  // namespace

TEST_CASE("hardening 6: --dry-run gives the sweep's verdict on the same directory", "[sweep_cli][hardening]") {
  const fs::path dir = scratch("h6dry");
  const fs::path a = write_sweep(dir, "a.yaml", "seeds: 1-2\nset: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n");
  const fs::path b = write_sweep(dir, "b.yaml", "seeds: 1-3\nset: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n");
  const fs::path out = dir / "out";
  REQUIRE(cli(sweep(a, out)).code == 0);
  // Another sweep's directory: both refuse, with one message.
  const CliResult dry = cli(sweep(b, out, " --dry-run")), real = cli(sweep(b, out));
  CHECK(dry.code == 2);
  CHECK(real.code == 2);
  CHECK(dry.err == real.err);
  CHECK_THAT(dry.err, Contains("holds the runs of a different sweep"));
  // A directory in use: both refuse, naming this process.
  {
    const auto lock = obs_track::sweep::DirectoryLock::acquire(out, std::nullopt);
    const CliResult d = cli(sweep(a, out, " --dry-run")), r = cli(sweep(a, out));
    CHECK(d.code == 1);
    CHECK(r.code == 1);
    CHECK(d.err == r.err);
    CHECK_THAT(d.err, Contains("(pid " + std::to_string(::getpid())));
  }
  // A file where the directory should be.
  std::ofstream(dir / "file") << "x";
  CHECK(cli(sweep(a, dir / "file", " --dry-run")).code == 1);
  CHECK(cli(sweep(a, dir / "file")).code == 1);
  // The same sweep again: accepted, all finished.
  const CliResult again = cli(sweep(a, out, " --dry-run"));
  CHECK(again.code == 0);
  CHECK_THAT(again.out, Contains("4 runs (2 grid points x 2 seeds), 4 already finished"));
  fs::remove_all(dir);
}

TEST_CASE("hardening 6: a deleted plan.csv or an edited result.csv cannot pass old results as new", "[sweep_cli][hardening]") {
  const fs::path dir = scratch("h6hash");
  const fs::path a = write_sweep(dir, "a.yaml", "seeds: 1-2\nset: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n");
  const fs::path b = write_sweep(dir, "b.yaml", "seeds: 1-2\nset: {simulation.duration: 2}\naxes:\n  - filter.type: [none, cbf]\n");
  const fs::path out = dir / "out";
  REQUIRE(cli(sweep(a, out)).code == 0);
  // Delete plan.csv and run another sweep with the same run names: the landed sweep took every
  // result.csv there as finished. Now none counts: their scenario hashes are another plan's.
  fs::remove(out / "plan.csv");
  const CliResult dry = cli(sweep(b, out, " --dry-run"));
  CHECK(dry.code == 0);
  CHECK_THAT(dry.out, Contains("4 runs (2 grid points x 2 seeds), 0 already finished"));
  REQUIRE(cli(sweep(b, out)).code == 0);
  const std::string runs = slurp(out / "runs.csv");
  // Every row is b's (10 s runs: 11 samples), none a's.
  CHECK(lines(runs) == 5);
  const std::string result = slurp(out / "0000_type=none_seed=1" / "result.csv");
  CHECK(lines(result) == 3);
  CHECK_THAT(result, Contains("scenario_hash,"));

  // Edit one result's hash: collect no longer counts it (missing, stale), the sweep reruns it.
  const fs::path edited = out / "0001_type=none_seed=2" / "result.csv";
  std::string text = slurp(edited);
  text.replace(text.rfind(',') + 1, 4, "dead");
  std::ofstream(edited, std::ios::trunc) << text;
  const CliResult collected = cli("collect '" + out.string() + "'");
  CHECK(collected.code == 3);
  CHECK_THAT(collected.err, Contains("1 of them hold a stale result.csv"));
  CHECK_THAT(cli(sweep(b, out, " --dry-run")).out, Contains("3 already finished"));
  CHECK(cli(sweep(b, out)).code == 0);
  CHECK(slurp(edited) != text);
  fs::remove_all(dir);
}

TEST_CASE("hardening 6: an edited track file of a recorded target cannot pass old results as new", "[sweep_cli][hardening]") {
  // The run's scenario names the track by its path only; its hash must still see the fixes.
  const fs::path dir = scratch("h6track");
  fs::create_directories(dir);
  const auto write_track = [&](double x_end) {
    std::ofstream(dir / "track.csv", std::ios::trunc) << "t,x,y\n0,0,0\n20," << x_end << ",0\n";
  };
  write_track(1.0);
  std::ofstream(dir / "base.yaml") << "schema_version: 1\nvehicle:\n  type: unicycle\ntarget:\n  type: recorded\n"
                                      "  file: track.csv\n";
  std::ofstream(dir / "s.yaml") << "sweep_version: 1\nbase: base.yaml\ntimeseries: false\nseeds: 1-2\n"
                                   "set: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n";
  const fs::path out = dir / "out";
  REQUIRE(cli(sweep(dir / "s.yaml", out)).code == 0);
  CHECK_THAT(cli(sweep(dir / "s.yaml", out, " --dry-run")).out, Contains("4 already finished"));
  write_track(2.0);
  const CliResult dry = cli(sweep(dir / "s.yaml", out, " --dry-run")), real = cli(sweep(dir / "s.yaml", out));
  INFO(dry.out << dry.err);
  CHECK_THAT(dry.out + dry.err, !Contains("4 already finished"));
  CHECK(dry.code == real.code);
  CHECK(dry.err == real.err);
  fs::remove_all(dir);
}

TEST_CASE("hardening 6: axis values with a line break are refused, and commas, quotes and slashes are quoted", "[sweep_cli][hardening]") {
  const fs::path dir = scratch("h6values");
  for (const char* value : {"\"a\\nb\"", "\"a\\rb\"", "\"tab\\there\"", "\"nul\\0\""}) {
    const fs::path f = write_sweep(dir, "bad.yaml", std::string("axes:\n  - name: [") + value + ", plain]\n");
    const CliResult r = cli(sweep(f, dir / "out", " --dry-run"));
    INFO(value << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Contains("bad.yaml:5:") && Contains("without line breaks or control characters"));
  }
  const fs::path set = write_sweep(dir, "set.yaml", "set: {name: \"x\\ny\"}\n");
  CHECK(cli(sweep(set, dir / "out", " --dry-run")).code == 2);
  CHECK(!fs::exists(dir / "out"));

  // Text a CSV must quote and a file name cannot hold: a real sweep, collected and read back.
  const fs::path odd = write_sweep(
      dir, "odd.yaml", "set: {simulation.duration: 1}\naxes:\n  - name: [\"a,b\", \"say \\\"hi\\\"\", \"x/y\", \"..\"]\n");
  const fs::path out = dir / "odd";
  const CliResult r = cli(sweep(odd, out));
  INFO(r.err);
  REQUIRE(r.code == 0);
  // Every row of runs.csv reads back with the header's fields, and its name column is the value.
  std::istringstream runs(slurp(out / "runs.csv"));
  std::string line;
  std::getline(runs, line);
  const std::vector<std::string> header = obs_track::sweep::split_csv_line(line);
  const std::size_t column = 4;  // run,name,status,error, then the varied key
  REQUIRE(header.at(column) == "name");
  std::vector<std::string> values;
  while (std::getline(runs, line)) {
    const std::vector<std::string> f = obs_track::sweep::split_csv_line(line);
    CHECK(f.size() == header.size());
    values.push_back(f[column]);
  }
  CHECK(values == std::vector<std::string>{"\"a,b\"", "\"say \\\"hi\\\"\"", "\"x/y\"", "\"..\""});
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory()) CHECK(e.path().filename().string().find('/') == std::string::npos);
  CHECK(fs::exists(out / "0002_name=~x~y~" / "result.csv"));
  CHECK(cli("collect '" + out.string() + "'").code == 0);
  fs::remove_all(dir);
}

TEST_CASE("hardening 5/6: run names longer than a file system allows are shortened with a hash and stay unique",
          "[sweep][hardening]") {
  // Six keys of two 40-character values: names of about 290 bytes, past NAME_MAX (255).
  std::string body = "set: {simulation.duration: 1}\naxes:\n";
  const std::string tail(38, '1');
  for (const char* key : {"noise.range_std", "noise.heading_std", "noise.speed_std", "filter.gamma",
                          "target.amplitude_x", "target.amplitude_y"})
    body += std::string("  - ") + key + ": [0." + tail + "1, 0." + tail + "2]\n";
  const obs_track::sweep::SweepSpec spec = obs_track::sweep::load_sweep_spec_text(
      "sweep_version: 1\nbase: " + kBase + "\n" + body, obs_track::test::source_path("scenarios/studies/x.yaml"));
  const obs_track::sweep::SweepPlan plan = obs_track::sweep::plan_sweep(spec, {});
  REQUIRE(plan.runs.size() == 64);
  std::set<std::string> names;
  for (const auto& run : plan.runs) {
    INFO(run.name);
    CHECK(run.name.size() <= 200);
    CHECK(run.name.rfind("_h") == 182);
    names.insert(run.name);
  }
  CHECK(names.size() == 64);
}

TEST_CASE("hardening 6: a lock message names only live holders", "[sweep_cli][hardening]") {
  const fs::path dir = scratch("h6lock");
  const fs::path a = write_sweep(dir, "a.yaml", "set: {simulation.duration: 1}\naxes:\n  - filter.type: [none, cbf]\n");
  const fs::path out = dir / "out";
  {
    // Two shards run; the whole sweep is refused and told which, with their pids.
    const auto one = obs_track::sweep::DirectoryLock::acquire(out, obs_track::sweep::Shard{1, 3});
    const auto two = obs_track::sweep::DirectoryLock::acquire(out, obs_track::sweep::Shard{3, 3});
    const CliResult r = cli(sweep(a, out));
    CHECK(r.code == 1);
    const std::string pid = "(pid " + std::to_string(::getpid()) + " on ";
    CHECK_THAT(r.err, Contains("shards running: 1-of-3 " + pid) && Contains("3-of-3 " + pid));
  }
  {
    // A lock file naming a process that is gone, held (by this process) without recording:
    // no name at all rather than a dead one.
    std::ofstream(out / "sweep.lock", std::ios::trunc) << "pid 2147483646 on " << [] {
      char host[256] = "";
      ::gethostname(host, sizeof host - 1);
      return std::string(host);
    }() << "\n";
    auto held = obs_track::io::LockFile::try_acquire(out / "sweep.lock", obs_track::io::LockFile::Mode::exclusive);
    REQUIRE(held);
    const CliResult r = cli(sweep(a, out));
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Contains("in use by another obs_track sweep or collect; the lock"));
    CHECK(r.err.find("2147483646") == std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("hardening 4: work is limited on the product of its factors, and refusing is cheap", "[cli][hardening]") {
  const fs::path dir = scratch("h4");
  fs::create_directories(dir);
  // Each factor inside its own limit, their product weeks of compute: horizon 50 x 100000
  // evaluations x 0.04 per prediction step x 1501 samples.
  const std::string mpc = " --set controller.nominal=observability_mpc --set controller.observability_mpc.horizon=50 "
                          "--set controller.observability_mpc.max_evaluations=100000 --set simulation.duration=300";
  const CliResult r = cli("run scenarios/paper/table1/output_nocbf.yaml -o '" + (dir / "run").string() + "'" + mpc);
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Contains("obs_track run: 1 runs of each of 1 scenario(s) are 300201501 sample-equivalents") &&
                        Contains("1501 samples x 200001 per sample = 1 + max_evaluations 100000 x horizon 50 x 0.04") &&
                        Contains("above the limit of 2e+08") && Contains("--force"));
  CHECK(!fs::exists(dir / "run"));
  CHECK(cli("validate scenarios/paper/table1/output_nocbf.yaml" + mpc).code == 0);  // each factor is valid

  // A sweep of a million grid points is refused before one is resolved, at once.
  const fs::path huge = write_sweep(dir, "huge.yaml",
                                    "axes:\n  - noise.range_std: [" + [] {
                                      std::string v;
                                      for (int i = 1; i <= 1000; ++i) v += (i > 1 ? ", " : "") + std::to_string(i);
                                      return v;
                                    }() + "]\n  - filter.gamma: [" + [] {
                                      std::string v;
                                      for (int i = 1; i <= 1000; ++i) v += (i > 1 ? ", " : "") + std::to_string(i);
                                      return v;
                                    }() + "]\n");
  const auto start = std::chrono::steady_clock::now();
  const CliResult s = cli(sweep(huge, dir / "out", " --dry-run"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(3));
  CHECK(s.code == 2);
  CHECK(lines(s.err) == 1);
  CHECK_THAT(s.err, Contains("1000000 grid points, above the limit of 100000 grid points"));
  // A sweep of MPC runs whose product is too much, with the numbers.
  const fs::path mpc_sweep = write_sweep(dir, "mpc.yaml",
                                         "seeds: 1-1000\nset: {controller.nominal: observability_mpc, "
                                         "controller.observability_mpc.max_evaluations: 1000}\naxes:\n"
                                         "  - controller.observability_mpc.beta: [0.1, 0.5]\n");
  const CliResult m = cli(sweep(mpc_sweep, dir / "out", " --dry-run"));
  CHECK(m.code == 2);
  CHECK(lines(m.err) == 1);
  CHECK_THAT(m.err, Contains("1000 runs of each of 2 scenario(s) are 502902000 sample-equivalents") &&
                        Contains("1251 samples x 201 per sample = 1 + max_evaluations 1000 x horizon 5 x 0.04"));
  CHECK(cli(sweep(mpc_sweep, dir / "out", " --dry-run --force")).code == 0);
  fs::remove_all(dir);
}
