// Hardening, second round, against the obs_track executable: every input ends in a
// clear refusal or a correct result. One test case per class of input:
//   1. integers at and beyond their range (seeds near 2^64, -j, grid products);
//   2. inputs that are not regular files (devices, FIFOs, pipes, huge files);
//   5. output paths (never replace a non-file, nothing left on exit 2/3, sets all-new or
//      all-old on exit 1, a lock per output directory);
//   8. scripts that hand paths to a shell (sweep-slurm.sh's --wrap).
// Each refusal must be exit 2 (or 1 for an output problem) and one line naming what and the limit.

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "child_process.hpp"
#include "cli_support.hpp"
#include "obs_track/io/lock_file.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;

namespace {

const std::string kScenario = "scenarios/paper/table1/output_nocbf.yaml";
const std::string kShort = " --set simulation.duration=1";  // 6 samples: a run of a millisecond

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// A refusal: the exit code, one line, and every piece of `parts` in it.
void check_refusal(const CliResult& r, int code, const std::vector<std::string>& parts) {
  INFO(r.err);
  CHECK(r.code == code);
  CHECK(lines(r.err) == 1);
  for (const std::string& p : parts) CHECK_THAT(r.err, Contains(p));
}

std::string sq(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

TEST_CASE("hardening 1: seeds near 2^64, negative or overflowing seeds and -j are counted or refused", "[cli][hardening]") {
  const fs::path dir = scratch("h1");
  fs::create_directories(dir);
  const std::string csv = sq(dir / "t.csv");
  // The top seed and a range that ends there: counted, not looped past 2^64 - 1 (which wrapped
  // to 0 and never ended).
  CliResult r = cli("table " + kScenario + " --seeds 18446744073709551615 -o " + csv + kShort);
  CHECK(r.code == 0);
  CHECK_THAT(slurp(dir / "t.csv"), Contains(",18446744073709551615,"));
  r = cli("table " + kScenario + " --seeds 18446744073709551613-18446744073709551615 -o " + csv + kShort);
  CHECK(r.code == 0);
  CHECK_THAT(slurp(dir / "t.csv"), Contains(",18446744073709551613-18446744073709551615,"));
  for (const char* bad : {"18446744073709551615-18446744073709551616", "-1", "5-3", "0-1000000", "1e3", "-"})
    check_refusal(cli("table " + kScenario + " --seeds " + bad + " -o " + csv), 2,
                  {"--seeds", "18446744073709551615", "at most 1000000 seeds"});

  for (const char* bad : {"-1", "18446744073709551616", "1e3", "0x10", ""})
    check_refusal(cli("run " + kScenario + " -o " + sq(dir / "run") + " --seed '" + bad + "'"), 2,
                  {"--seed", "from 0 to 18446744073709551615"});
  CHECK(!fs::exists(dir / "run"));
  r = cli("run " + kScenario + " -o " + sq(dir / "run") + " --seed 18446744073709551615" + kShort);
  CHECK(r.code == 0);
  CHECK_THAT(slurp(dir / "run" / "scenario.yaml"), Contains("seed: 18446744073709551615"));

  for (const char* jobs : {"-1", "1025", "2000000000"})
    check_refusal(cli("table " + kScenario + " -j " + jobs + " -o " + csv), 2, {"-j", "from 1 to 1024"});
  check_refusal(cli("table " + kScenario + " -j 99999999999 -o " + csv), 2, {"-j"});  // not an int: CLI11's own

  // A sweep's seeds up to 2^64 - 1, and a grid whose size overflows 64 bits (64 axes of two
  // values wrapped the product to 0 runs, and exit 0).
  const fs::path top = dir / "top.yaml";
  std::ofstream(top) << "sweep_version: 1\nbase: " << obs_track::test::source_path(kScenario)
                     << "\nseeds: 18446744073709551614-18446744073709551615\nset: {simulation.duration: 1}\n"
                     << "axes:\n  - filter.type: [none, cbf]\n";
  r = cli("sweep " + sq(top) + " -o " + sq(dir / "sw") + " --dry-run");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("4 runs (2 grid points x 2 seeds)"));
  const fs::path wide = dir / "wide.yaml";
  {
    std::ofstream out(wide);
    out << "sweep_version: 1\nbase: " << obs_track::test::source_path(kScenario) << "\naxes:\n";
    for (int k = 0; k < 64; ++k) out << "  - key" << k << ": [1, 2]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  check_refusal(cli("sweep " + sq(wide) + " -o " + sq(dir / "sw") + " --dry-run --force"), 2,
                {"18446744073709551616 grid points", "above the limit of 10000000 runs"});
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
  fs::remove_all(dir);
}

TEST_CASE("hardening 2: devices, FIFOs, pipes and huge files are refused before they are read", "[cli][hardening]") {
  const fs::path dir = scratch("h2");
  fs::create_directories(dir);
  const fs::path fifo = dir / "fifo.yaml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const fs::path big = dir / "big.yaml";
  {
    std::ofstream out(big);
    out << "schema_version: 1\n";
    out << std::string(5u << 20, '#') << '\n';  // 5 MiB of comment: above the 4 MiB cap
  }
  const std::vector<std::pair<std::string, std::string>> inputs{
      {"/dev/zero", "it is a character device, not a regular file"},
      {fifo.string(), "it is a FIFO or pipe, not a regular file"},
      {big.string(), "it is 5242899 bytes or more, above the limit of 4194304 bytes for an input file"},
      {dir.string(), "it is a directory"}};
  for (const auto& [path, why] : inputs) {
    check_refusal(cli("validate " + sq(path)), 2, {path + ": cannot read file (" + why});
    check_refusal(cli("sweep " + sq(path) + " -o " + sq(dir / "out") + " --dry-run"), 2,
                  {path + ": cannot read the sweep file (" + why});
    check_refusal(cli("table " + kScenario + " --paper " + sq(path) + " -o " + sq(dir / "t.csv")), 2,
                  {path + ": cannot read file (" + why});
  }
  // /dev/stdin is a pipe under a shell pipeline (refused), a regular file under a redirection.
  check_refusal(cli("validate /dev/stdin < /dev/null"), 2, {"/dev/stdin: cannot read file (it is a character device"});
  const obs_track::test::ChildResult piped =
      obs_track::test::run_cli({"validate", "/dev/stdin"}, dir / "err", [] {
        int ends[2];
        if (::pipe(ends) != 0) ::_exit(126);
        ::close(ends[1]);  // an empty pipe: a reader would see its end at once, or wait for a writer
        ::dup2(ends[0], 0);
      });
  CHECK(piped.code == 2);
  CHECK_THAT(piped.err, Contains("/dev/stdin: cannot read file (it is a FIFO or pipe, not a regular file)"));
  CHECK(cli("validate /dev/stdin < " + kScenario).code == 0);
  CHECK(!fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("hardening 5: outputs never replace a non-file, leave nothing on exit 3, and stay whole on exit 1",
          "[cli][hardening]") {
  const fs::path dir = scratch("h5");
  fs::create_directories(dir);

  // A FIFO or a directory where summary.csv or the table goes: refused, and still there (the
  // landed run removed summary.csv, whatever it was, before writing).
  const fs::path run_dir = dir / "run";
  fs::create_directories(run_dir);
  REQUIRE(::mkfifo((run_dir / "summary.csv").c_str(), 0600) == 0);
  CliResult r = cli("run " + kScenario + " -o " + sq(run_dir) + kShort);
  check_refusal(r, 1, {"summary.csv", "not a regular file"});
  CHECK(fs::is_fifo(run_dir / "summary.csv"));
  CHECK(!fs::exists(run_dir / "timeseries.csv"));  // nothing of the set was renamed into place
  fs::create_directories(dir / "t.csv");
  check_refusal(cli("table " + kScenario + " -o " + sq(dir / "t.csv") + kShort), 1, {"t.csv", "not a regular file"});
  CHECK(fs::is_directory(dir / "t.csv"));
  check_refusal(cli("table " + kScenario + " -o " + sq(dir / "a.csv") + " --markdown " + sq(dir / "a.csv")), 2,
                {"a.csv is given for two outputs"});

  // Exit 3 (a run that fails) leaves nothing: the directory and the parents it created.
  r = cli("run " + kScenario + " -o " + sq(dir / "new" / "a" / "b") + kShort + " --set fault.nonfinite_derivative_at=0.5");
  CHECK(r.code == 3);
  CHECK(!fs::exists(dir / "new"));

  // Exit 1 (a full disk, here RLIMIT_FSIZE) keeps an earlier complete set whole: the landed run
  // had removed summary.csv first. table's CSV and markdown are all new or all old.
  const fs::path kept = dir / "kept";
  REQUIRE(cli("run " + kScenario + " -o " + sq(kept) + kShort).code == 0);
  const std::string summary = slurp(kept / "summary.csv"), series = slurp(kept / "timeseries.csv");
  auto full_disk = [] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{20 * 1024, 20 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  };
  const std::string scenario = obs_track::test::source_path(kScenario);
  obs_track::test::ChildResult c = obs_track::test::run_cli(
      {"run", scenario, "-o", kept.string(), "--seed", "7", "--set", "simulation.duration=100"}, dir / "err1", full_disk);
  CHECK(c.code == 1);
  CHECK(slurp(kept / "summary.csv") == summary);
  CHECK(slurp(kept / "timeseries.csv") == series);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(kept)) ++entries;
  CHECK(entries == 3);  // no temporary, no lock file

  REQUIRE(cli("table " + kScenario + " -o " + sq(dir / "tab.csv") + " --markdown " + sq(dir / "tab.md") + kShort)
              .code == 0);
  const std::string csv = slurp(dir / "tab.csv"), md = slurp(dir / "tab.md");
  // A scenario name of 30 kB: the markdown (written first) no longer fits, the CSV would.
  c = obs_track::test::run_cli({"table", scenario, "-o", (dir / "tab.csv").string(), "--markdown", (dir / "tab.md").string(),
                                "--seeds", "2", "--set", "simulation.duration=1", "--set", "name=" + std::string(30000, 'x')},
                               dir / "err2", full_disk);
  CHECK(c.code == 1);
  CHECK_THAT(c.err, Contains("tab.md"));
  CHECK(slurp(dir / "tab.csv") == csv);
  CHECK(slurp(dir / "tab.md") == md);

  // Two commands on one output directory: the second is refused and names the first, alive.
  {
    const obs_track::io::LockFile held = obs_track::io::lock_output_directory(kept);
    check_refusal(cli("run " + kScenario + " -o " + sq(kept) + kShort), 1,
                  {"another obs_track command is writing into it (pid " + std::to_string(::getpid())});
    check_refusal(cli("table " + kScenario + " -o " + sq(kept / "t.csv") + kShort), 1,
                  {"another obs_track command is writing into it (pid " + std::to_string(::getpid())});
  }
  CHECK(!fs::exists(kept / ".obs_track.lock"));  // removed when released
  CHECK(cli("run " + kScenario + " -o " + sq(kept) + kShort).code == 0);
  fs::remove_all(dir);
}

TEST_CASE("hardening 8: sweep-slurm.sh hands a path with a space, a quote and $(...) to its shells as written",
          "[cli][hardening]") {
  const fs::path dir = scratch("h8");
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  // A fake sbatch: prints a job id; for --wrap it runs the text with sh, as Slurm does. A fake
  // obs_track records its arguments, one a line.
  const fs::path calls = dir / "calls.txt";
  std::ofstream(bin / "sbatch") << "#!/bin/sh\nfor a in \"$@\"; do case \"$a\" in --wrap=*) sh -c \"${a#--wrap=}\";; "
                                   "esac; done\necho 4242\n";
  std::ofstream(bin / "obs_track") << "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> '" << calls.string()
                                   << "'\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  fs::permissions(bin / "obs_track", fs::perms::owner_all);
  const std::string out = (dir / "out dir 'quoted' x'$(touch pwned)'y").string();
  const std::string command = "cd '" + dir.string() + "' && PATH='" + bin.string() + "':\"$PATH\" OBS_TRACK='" +
                              (bin / "obs_track").string() + "' bash '" +
                              obs_track::test::source_path("scripts/sweep-slurm.sh") + "' sweep.yaml \"$OUT\" 2 >/dev/null 2>&1";
  ::setenv("OUT", out.c_str(), 1);
  const int status = std::system(command.c_str());
  ::unsetenv("OUT");
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(!fs::exists(dir / "pwned"));  // $(...) was not run by any shell
  const std::string recorded = slurp(calls);
  // The dry run, then the collect job's command, each with the directory as one argument.
  CHECK_THAT(recorded, Contains("sweep\nsweep.yaml\n-o\n" + out + "\n--dry-run\n"));
  CHECK_THAT(recorded, Contains("collect\n" + out + "\n"));
  CHECK(fs::is_directory(fs::path(out) / "slurm"));
  fs::remove_all(dir);
}
