// Hardening, third round, class 1 and class 2. Class 1: the files the program itself wrote (a sweep's plan.csv and
// result.csv, the paper's values file) are read back as untrusted input: through the regular-file,
// size-limited reader, every number whole and finite or named by its file, line and field, a
// non-finite metric never aggregated, CRLF and a byte-order mark read as the scenarios' are.
// Class 2: links and special files in output directories are never followed, replaced or removed,
// and an output that is an input is refused.

#include <sys/resource.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <vector>
#include <fstream>
#include <sstream>

#include "child_process.hpp"
#include "cli_support.hpp"
#include "obs_track/math/sha256.hpp"
#include "obs_track/report/column_stats.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

namespace {

const std::string kBase = obs_track::test::source_path("scenarios/paper/table1/output_nocbf.yaml");

// A sweep of four short runs, run once; returns its output directory.
fs::path small_sweep(const std::string& name) {
  const fs::path dir = scratch(name);
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.yaml") << "sweep_version: 1\nbase: " << kBase
                                    << "\ntimeseries: false\nseeds: 1-2\naxes:\n  - filter.gamma: [0.1, 0.2]\n"
                                       "set:\n  simulation.duration: 2\n";
  REQUIRE(cli("sweep '" + (dir / "sweep.yaml").string() + "' -o '" + (dir / "out").string() + "'").code == 0);
  return dir;
}

// The CSV text with one field of its second line replaced.
std::string with_field(const std::string& text, const std::string& column, const std::string& value) {
  std::istringstream in(text);
  std::string header, row, rest, line;
  std::getline(in, header);
  std::getline(in, row);
  while (std::getline(in, line)) rest += line + "\n";
  std::vector<std::string> names, cells;
  std::stringstream h(header), r(row);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == column) cells[i] = value;
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return header + "\n" + out + "\n" + rest;
}

// One field of a CSV text's second line.
std::string field_of(const std::string& text, const std::string& column) {
  std::istringstream in(text);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::stringstream h(header), r(row);
  for (std::string name, cell; std::getline(h, name, ',') && std::getline(r, cell, ',');)
    if (name == column) return cell;
  return "(no column " + column + ")";
}

}  // namespace

TEST_CASE("hardening 3.1: a result.csv with a non-finite metric is never aggregated, and its run is done again",
          "[sweep_cli][hardening]") {
  const fs::path dir = small_sweep("h31_nan");
  const fs::path out = dir / "out";
  const fs::path result = out / "0000_gamma=0.1_seed=1" / "result.csv";
  const std::string good = slurp(result);
  for (const std::string bad : {"nan", "inf", "1.2.3x", ""}) {
    std::ofstream(result, std::ios::trunc) << with_field(good, "est_err_mean_m", bad);
    const CliResult collected = cli("collect '" + out.string() + "'");
    INFO(bad);
    CHECK(collected.code == 3);  // counted missing, not aggregated
    CHECK_THAT(collected.err, Contains("0000_gamma=0.1_seed=1/result.csv: line 2: est_err_mean_m: expected a finite "
                                       "number, got '" + bad + "'"));
    CHECK(slurp(out / "aggregate.csv").find(",nan,nan,nan,nan,nan,nan,0.") == std::string::npos);
    // The sweep says so and runs it again: the same result as the first time (clock columns aside).
    const CliResult again = cli("sweep '" + (dir / "sweep.yaml").string() + "' -o '" + out.string() + "'");
    CHECK(again.code == 0);
    CHECK_THAT(again.err, Contains("; the run is done again"));
    CHECK(field_of(slurp(result), "est_err_mean_m") == field_of(good, "est_err_mean_m"));
    CHECK(field_of(slurp(result), "obs_score_s") == field_of(good, "obs_score_s"));
  }
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.1: a result.csv or plan.csv that is not a regular file never blocks; plan numbers are whole",
          "[sweep_cli][hardening]") {
  const fs::path dir = small_sweep("h31_fifo");
  const fs::path out = dir / "out";
  const fs::path result = out / "0000_gamma=0.1_seed=1" / "result.csv";
  fs::remove(result);
  REQUIRE(::mkfifo(result.c_str(), 0600) == 0);
  const CliResult swept = cli("sweep '" + (dir / "sweep.yaml").string() + "' -o '" + out.string() + "'");
  CHECK(swept.code == 1);
  CHECK_THAT(swept.err, Contains("result.csv: cannot read file (it is a FIFO or pipe, not a regular file)"));
  const CliResult dry = cli("sweep '" + (dir / "sweep.yaml").string() + "' -o '" + out.string() + "' --dry-run");
  CHECK(dry.code == 1);  // --dry-run predicts the sweep's exit code
  CHECK(cli("collect '" + out.string() + "'").code == 1);
  fs::remove(result);

  const std::string plan = slurp(out / "plan.csv");
  std::string edited = plan;
  edited.replace(edited.find("\n1,") + 1, 2, "1x,");
  std::ofstream(out / "plan.csv", std::ios::trunc) << edited;
  const CliResult collected = cli("collect '" + out.string() + "'");
  CHECK(collected.code == 1);
  CHECK_THAT(collected.err, Contains("plan.csv:3: run: expected a whole number, got '1x'"));
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.1: the paper's values file reads CRLF and a BOM, and names a bad number's line and column",
          "[cli][hardening]") {
  const fs::path dir = scratch("h31_paper");
  fs::create_directories(dir);
  const std::string table = "table scenarios/paper/table1/output_cbf.yaml --seeds 1 --set simulation.duration=1 -o '" +
                            (dir / "t.csv").string() + "' --paper '" + (dir / "paper.csv").string() + "'";
  std::ofstream(dir / "paper.csv") << "\xEF\xBB\xBFscenario,est_err_max_m\r\ntable1/output_cbf,0.5\r\n";
  CHECK(cli(table).code == 0);
  std::ofstream(dir / "paper.csv", std::ios::trunc) << "scenario,est_err_max_m\ntable1/output_cbf,0.5abc\n";
  const CliResult bad = cli(table);
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Contains("paper.csv:2: est_err_max_m: expected a finite number, got '0.5abc'"));
  std::ofstream(dir / "paper.csv", std::ios::trunc) << "scenario,est_err_max_m\ntable1/output_cbf,nan\n";
  CHECK(cli(table).code == 2);
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.2: links and special files in output directories are never followed, replaced or removed",
          "[cli][hardening]") {
  const std::string scenario = "scenarios/paper/table1/output_cbf.yaml";
  const std::string run = "run " + scenario + " --set simulation.duration=1 -o ";
  const fs::path dir = scratch("h32");
  fs::create_directories(dir / "victims");
  std::ofstream(dir / "victims" / "keep.txt") << "keep\n";

  // A link at a result's name: exit 1, the link and what it names as they were, nothing else left.
  fs::create_directories(dir / "a");
  fs::create_symlink(dir / "victims" / "keep.txt", dir / "a" / "summary.csv");
  const CliResult a = cli(run + "'" + (dir / "a").string() + "'");
  CHECK(a.code == 1);
  CHECK_THAT(a.err, Contains("summary.csv': it exists and is a symbolic link"));
  CHECK(fs::is_symlink(fs::symlink_status(dir / "a" / "summary.csv")));
  CHECK(slurp(dir / "victims" / "keep.txt") == "keep\n");
  CHECK(std::distance(fs::directory_iterator(dir / "a"), fs::directory_iterator()) == 1);

  // A link at the lock's name, to a file that does not exist: never created, written or removed.
  fs::create_directories(dir / "b");
  fs::create_symlink(dir / "victims" / "planted", dir / "b" / ".obs_track.lock");
  const CliResult b = cli(run + "'" + (dir / "b").string() + "'");
  CHECK(b.code == 1);
  CHECK_THAT(b.err, Contains(".obs_track.lock': it is a symbolic link"));
  CHECK_FALSE(fs::exists(dir / "victims" / "planted"));
  CHECK(fs::is_symlink(fs::symlink_status(dir / "b" / ".obs_track.lock")));

  // A FIFO at the lock's name: refused at once, never blocking.
  fs::create_directories(dir / "c");
  REQUIRE(::mkfifo((dir / "c" / ".obs_track.lock").c_str(), 0600) == 0);
  const CliResult c = cli(run + "'" + (dir / "c").string() + "'");
  CHECK(c.code == 1);
  CHECK_THAT(c.err, Contains("not a regular file"));

  // An output that is an input: refused (exit 2) before anything is written.
  fs::copy_file(obs_track::test::source_path(scenario), dir / "s.yaml");
  const std::string before = slurp(dir / "s.yaml");
  const CliResult t = cli("table '" + (dir / "s.yaml").string() + "' --seeds 1 --set simulation.duration=1 -o '" +
                          (dir / "s.yaml").string() + "'");
  CHECK(t.code == 2);
  CHECK_THAT(t.err, Contains("it is the input file"));
  CHECK(slurp(dir / "s.yaml") == before);
  REQUIRE(cli(run + "'" + (dir / "r").string() + "'").code == 0);
  const CliResult r = cli("run '" + (dir / "r" / "scenario.yaml").string() + "' -o '" + (dir / "r").string() + "'");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("it is the input file"));
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.2: a sweep never writes through, or removes, a link in a run's place", "[sweep_cli][hardening]") {
  const fs::path dir = small_sweep("h32_sweep");
  const fs::path out = dir / "out";
  fs::create_directories(dir / "elsewhere");
  std::ofstream(dir / "elsewhere" / "keep.txt") << "keep\n";
  fs::remove_all(out / "0001_gamma=0.1_seed=2");
  fs::create_directory_symlink(dir / "elsewhere", out / "0001_gamma=0.1_seed=2");
  const CliResult swept = cli("sweep '" + (dir / "sweep.yaml").string() + "' -o '" + out.string() + "'");
  CHECK(swept.code == 1);
  CHECK_THAT(swept.err, Contains("0001_gamma=0.1_seed=2' exists and is not a directory"));
  CHECK(fs::is_symlink(fs::symlink_status(out / "0001_gamma=0.1_seed=2")));
  CHECK(std::distance(fs::directory_iterator(dir / "elsewhere"), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.4: a sweep's record covers its timeseries setting, and two shardings of one directory are refused",
          "[sweep_cli][hardening]") {
  const fs::path dir = small_sweep("h34");  // timeseries: false
  const fs::path out = dir / "out";
  // The same sweep with its timeseries wanted: its stored runs have none, so they are not its runs.
  std::string spec = slurp(dir / "sweep.yaml");
  spec.replace(spec.find("timeseries: false"), 17, "timeseries: true");
  std::ofstream(dir / "with_timeseries.yaml") << spec;
  const CliResult switched = cli("sweep '" + (dir / "with_timeseries.yaml").string() + "' -o '" + out.string() + "'");
  CHECK(switched.code == 2);
  CHECK_THAT(switched.err, Contains("holds the runs of a different sweep"));

  const fs::path sharded = dir / "sharded";
  const std::string sweep = "sweep '" + (dir / "sweep.yaml").string() + "' -o '" + sharded.string() + "'";
  REQUIRE(cli(sweep + " --shard 1/2").code == 0);
  for (const std::string other : {" --shard 1/3", " --shard 1/3 --dry-run"}) {
    const CliResult r = cli(sweep + other);
    INFO(other);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("its runs are split into shards as 'shards: 2'"));
  }
  CHECK(cli(sweep + " --shard 2/2").code == 0);
  CHECK(cli("collect '" + sharded.string() + "'").code == 0);
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.4: the resolved scenario names every file read by its SHA-256, and a changed file refuses it",
          "[run_cli][hardening]") {
  const fs::path dir = scratch("h34_sha");
  fs::create_directories(dir);
  fs::copy_file(obs_track::test::source_path("scenarios/examples/tracks/survey_boat.csv"), dir / "track.csv");
  std::string scenario = slurp(obs_track::test::source_path("scenarios/examples/recorded_track.yaml"));
  const std::size_t file = scenario.find("file:");
  REQUIRE(file != std::string::npos);
  scenario.replace(file, scenario.find('\n', file) - file, "file: track.csv");
  std::ofstream(dir / "s.yaml") << scenario;
  REQUIRE(cli("run '" + (dir / "s.yaml").string() + "' -o '" + (dir / "r").string() + "' --set simulation.duration=2").code == 0);
  const std::string resolved = slurp(dir / "r" / "scenario.yaml");
  // The hashes are those `sha256sum` prints for the two files (computed here independently of the
  // loader: the test vectors of tests/math/test_sha256.cpp fix the function).
  CHECK_THAT(resolved, Contains("file_sha256: \"" + obs_track::sha256_hex(slurp(dir / "track.csv")) + "\""));
  CHECK_THAT(resolved, Contains("(SHA-256 " + obs_track::sha256_hex(slurp(dir / "s.yaml")) + ")"));
  // The record reruns as it is; after one byte of the track changes, it is refused, located.
  CHECK(cli("validate '" + (dir / "r" / "scenario.yaml").string() + "'").code == 0);
  std::ofstream(dir / "track.csv", std::ios::app) << "\n";
  const CliResult changed = cli("validate '" + (dir / "r" / "scenario.yaml").string() + "'");
  CHECK(changed.code == 2);
  CHECK_THAT(changed.err, Contains("target.file_sha256: "));
  CHECK_THAT(changed.err, Contains("the file changed since the scenario was written"));
  // A scenario that names no hash takes any content, as before.
  CHECK(cli("validate '" + (dir / "s.yaml").string() + "'").code == 0);
  const CliResult bad = cli("validate '" + (dir / "s.yaml").string() + "' --set target.file_sha256=abc");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Contains("expected 64 lowercase hex digits"));
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.3: a table over several blocks of seeds gives the statistics of its runs and leaves nothing else",
          "[table_cli][hardening]") {
  // 300 seeds: two blocks of the table's fold (256 and 44). The per-scenario statistics must be
  // those of the --runs rows, every seed once and in order, and the directory must hold the
  // outputs only (the runs' records were nameless files there).
  const fs::path dir = scratch("h33_table");
  fs::create_directories(dir);
  const CliResult r = cli("table scenarios/paper/table1/state_nocbf.yaml scenarios/paper/table1/output_cbf.yaml --seeds 1-300 "
                          "--set simulation.duration=0.6 -j 2 -o '" + (dir / "t.csv").string() + "' --runs '" +
                          (dir / "runs.csv").string() + "' --claims '" + (dir / "claims.csv").string() + "'");
  REQUIRE(r.code == 2);  // --claims needs the four cases: refused before any run
  const CliResult ok = cli("table scenarios/paper/table1/state_nocbf.yaml scenarios/paper/table1/output_cbf.yaml --seeds 1-300 "
                           "--set simulation.duration=0.6 -j 2 -o '" + (dir / "t.csv").string() + "' --runs '" +
                           (dir / "runs.csv").string() + "'");
  REQUIRE(ok.code == 0);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  CHECK(names == std::set<std::string>{"t.csv", "runs.csv"});
  std::istringstream runs(slurp(dir / "runs.csv"));
  std::string line;
  std::getline(runs, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), "est_err_mean_m") - header.begin();
  REQUIRE(column < static_cast<long>(header.size()));
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, std::vector<long>> seeds;
  while (std::getline(runs, line)) {
    std::vector<std::string> f;
    for (std::istringstream in(line); std::getline(in, line, ',');) f.push_back(line);
    seeds[f[0]].push_back(std::stol(f[1]));
    values[f[0]].push_back(std::stod(f[static_cast<std::size_t>(column)]));
  }
  REQUIRE(values.size() == 2);
  std::vector<long> expected(300);
  for (long s = 1; s <= 300; ++s) expected[static_cast<std::size_t>(s - 1)] = s;
  std::istringstream table(slurp(dir / "t.csv"));
  std::getline(table, line);
  std::vector<std::string> table_header;
  for (std::istringstream h(line); std::getline(h, line, ',');) table_header.push_back(line);
  const auto mean_at = std::find(table_header.begin(), table_header.end(), "est_err_mean_m_mean") - table_header.begin();
  while (std::getline(table, line)) {
    std::vector<std::string> f;
    for (std::istringstream in(line); std::getline(in, line, ',');) f.push_back(line);
    INFO(f[0]);
    CHECK(seeds[f[0]] == expected);
    const obs_track::ColumnStats s = obs_track::column_stats(values[f[0]]);
    // The files hold 12 significant digits.
    CHECK(std::stod(f[static_cast<std::size_t>(mean_at)]) == Approx(s.mean).epsilon(1e-10));
    CHECK(std::stod(f[static_cast<std::size_t>(mean_at + 1)]) == Approx(s.std).epsilon(1e-8));
    CHECK(std::stod(f[static_cast<std::size_t>(mean_at + 2)]) == Approx(s.min).epsilon(1e-11));
    CHECK(std::stod(f[static_cast<std::size_t>(mean_at + 3)]) == Approx(s.max).epsilon(1e-11));
  }
  fs::remove_all(dir);
}

TEST_CASE("hardening 3.3: a full disk leaves nothing new behind, directories included", "[cli][faults][hardening]") {
  // RLIMIT_FSIZE makes every write past 64 kB fail (EFBIG) as a full disk would (ENOSPC); the
  // directories' start-up probes fit, the outputs do not. SIGXFSZ ignored, so write() returns it.
  auto full_disk = [] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  };
  const fs::path dir = scratch("h33_disk");
  fs::create_directories(dir);
  const std::string scenario = obs_track::test::source_path("scenarios/paper/table1/output_cbf.yaml");
  // A table into directories it creates, whose --runs file outgrows the disk.
  const fs::path table = dir / "new" / "deeper" / "t.csv";
  const auto t = obs_track::test::run_cli({"table", scenario, "--seeds", "1-200", "--set", "simulation.duration=1", "-o",
                                           table.string(), "--runs", (dir / "new" / "deeper" / "runs.csv").string()},
                                          dir / "err_table", full_disk);
  INFO(t.err);
  CHECK(t.code == 1);
  CHECK_THAT(t.err, Contains("File too large"));
  CHECK_FALSE(fs::exists(dir / "new"));
  // A sweep into a directory it creates, whose first timeseries outgrows the disk: no run stored,
  // so neither a run's directory nor the sweep's stays.
  std::ofstream(dir / "sweep.yaml") << "sweep_version: 1\nbase: " << scenario
                                    << "\nseeds: 1-2\nset:\n  simulation.duration: 100\n";
  const fs::path out = dir / "sweep_out";
  const auto sw = obs_track::test::run_cli({"sweep", (dir / "sweep.yaml").string(), "-o", out.string(), "-j", "1"},
                                           dir / "err_sweep", full_disk);
  INFO(sw.err);
  CHECK(sw.code == 1);
  CHECK_THAT(sw.err, Contains("cannot write results"));
  CHECK_FALSE(fs::exists(out));
  // Into a directory that was there, with a run finished before: the finished run stays (it is
  // a result), the failed ones leave nothing.
  std::ofstream(dir / "short.yaml") << "sweep_version: 1\nbase: " << scenario
                                    << "\nseeds: 1-2\nset:\n  simulation.duration: 100\n";
  REQUIRE(obs_track::test::run_cli({"sweep", (dir / "short.yaml").string(), "-o", out.string(), "-j", "1"}, dir / "err_ok")
              .code == 0);
  std::size_t runs_before = 0;
  for (const auto& e : fs::directory_iterator(out)) runs_before += e.is_directory();
  fs::remove_all(out / "0001_seed=2");
  const auto resumed = obs_track::test::run_cli({"sweep", (dir / "short.yaml").string(), "-o", out.string(), "-j", "1"},
                                                dir / "err_resume", full_disk);
  INFO(resumed.err);
  CHECK(resumed.code == 1);
  CHECK(fs::exists(out / "0000_seed=1" / "result.csv"));
  CHECK_FALSE(fs::exists(out / "0001_seed=2"));
  std::size_t runs_after = 0;
  for (const auto& e : fs::directory_iterator(out)) runs_after += e.is_directory();
  CHECK(runs_after == runs_before - 1);
  fs::remove_all(dir);
}
