// Faults that must lose nothing, injected for real against the obs_track executable: a solver
// failure, a SIGKILL in the middle of a run, an unwritable directory, a disk that fills up.
// The promise under test: a final-named output file is either absent or complete.

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using obs_track::test::ChildResult;
using obs_track::test::read_text;
using obs_track::test::run_cli;
using obs_track::test::source_path;

namespace {

const std::string kUnicycle = source_path("scenarios/paper/table1/output_cbf.yaml");

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("obs_track_faults_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::size_t count_lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// Every final-named file in `dir` is complete for a run of `samples` samples: whole lines, the
// right number of rows, the same number of fields on every row, a scenario that loads.
void check_complete_or_absent(const fs::path& dir, std::size_t samples) {
  if (fs::exists(dir / "timeseries.csv")) {
    const std::string ts = read_text(dir / "timeseries.csv");
    REQUIRE(!ts.empty());
    CHECK(ts.back() == '\n');
    CHECK(count_lines(ts) == samples + 1);
    const std::size_t fields = std::count(ts.begin(), ts.begin() + static_cast<long>(ts.find('\n')), ',');
    const std::size_t last_start = ts.rfind('\n', ts.size() - 2) + 1;
    CHECK(static_cast<std::size_t>(std::count(ts.begin() + static_cast<long>(last_start), ts.end(), ',')) == fields);
  }
  if (fs::exists(dir / "summary.csv")) {
    const std::string summary = read_text(dir / "summary.csv");
    CHECK(count_lines(summary) == 2);
    CHECK(summary.rfind("scenario,vehicle,", 0) == 0);
    // summary.csv is written last: if it is there, so are the others.
    CHECK(fs::exists(dir / "timeseries.csv"));
    CHECK(fs::exists(dir / "scenario.yaml"));
  }
  if (fs::exists(dir / "scenario.yaml")) {
    CHECK_NOTHROW(obs_track::io::load_scenario((dir / "scenario.yaml").string()));
  }
}

}  // namespace

TEST_CASE("an injected non-finite derivative fails the run with time, state and CVODE's message, and nothing is written",
          "[cli][faults]") {
  const fs::path out = fresh_dir("nonfinite");
  const ChildResult r = run_cli({"run", kUnicycle, "-o", out.string(), "--set", "fault.nonfinite_derivative_at=12.3"},
                                fresh_dir("nonfinite.err"));
  CHECK(r.code == 3);
  INFO(r.err);
  CHECK(r.err.find("run failed (seed 1)") != std::string::npos);
  CHECK(r.err.find("CVODE") != std::string::npos);                                   // the solver's own message
  CHECK(r.err.find("right-hand side was non-finite from t = 12.3") != std::string::npos);
  CHECK(r.err.find("at t = 12.3 s, state x=") != std::string::npos);                 // where it broke down
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);                           // one line
  CHECK(!fs::exists(out));                                                            // not even the directory
}

TEST_CASE("an injected failure keeps an earlier run's complete results intact", "[cli][faults]") {
  const fs::path out = fresh_dir("keep");
  REQUIRE(run_cli({"run", kUnicycle, "-o", out.string(), "--set", "simulation.duration=10"}, fresh_dir("keep.err")).code == 0);
  const std::string before = read_text(out / "summary.csv");
  const ChildResult r = run_cli({"run", kUnicycle, "-o", out.string(), "--set", "fault.nonfinite_derivative_at=1"},
                                fresh_dir("keep2.err"));
  CHECK(r.code == 3);
  CHECK(read_text(out / "summary.csv") == before);
  CHECK(names_in(out) == std::vector<std::string>{"scenario.yaml", "summary.csv", "timeseries.csv"});
  fs::remove_all(out);
}

TEST_CASE("kill -9 in the middle of a run leaves no final-named file that is incomplete", "[cli][faults][slow]") {
  // 10000 s at 5 Hz: 50001 samples, a timeseries of about 20 MB, long enough to kill both while
  // computing and while writing.
  const std::size_t samples = 50001;
  const std::vector<std::string> base = {"run", kUnicycle, "--set", "simulation.duration=10000"};

  SECTION("killed while computing: nothing final-named exists") {
    const fs::path out = fresh_dir("kill_compute");
    std::vector<std::string> args = base;
    args.insert(args.end(), {"-o", out.string()});
    const auto child = obs_track::test::start_cli(args, fresh_dir("kill_compute.err"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(child.pid, SIGKILL);
    const ChildResult r = obs_track::test::wait_for(child);
    REQUIRE(r.signal == SIGKILL);  // it was still running: the kill is real
    for (const char* f : {"timeseries.csv", "summary.csv", "scenario.yaml"}) CHECK(!fs::exists(out / f));
    fs::remove_all(out);
  }
  SECTION("killed as soon as the first output starts to be written: what exists is complete") {
    const fs::path out = fresh_dir("kill_write");
    std::vector<std::string> args = base;
    args.insert(args.end(), {"-o", out.string()});
    const auto child = obs_track::test::start_cli(args, fresh_dir("kill_write.err"));
    // Poll for a temporary of a result file (not the start-up write probe), then kill at once.
    bool writing = false;
    for (int i = 0; i < 600000 && !writing; ++i) {
      for (const std::string& n : names_in(out))
        if (n.size() > 4 && n.ends_with(".tmp") && n.find("write_probe") == std::string::npos) writing = true;
      if (!writing) std::this_thread::sleep_for(std::chrono::microseconds(100));
      if (::waitpid(child.pid, nullptr, WNOHANG) == child.pid) break;  // finished before we saw it
    }
    ::kill(child.pid, SIGKILL);
    obs_track::test::wait_for(child);
    INFO("files: " << names_in(out).size());
    CHECK(writing);
    check_complete_or_absent(out, samples);
    fs::remove_all(out);
  }
}

TEST_CASE("an output directory that cannot be created is reported with its path before the run", "[cli][faults]") {
  const fs::path dir = fresh_dir("blocked");
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "not a directory\n";
  const fs::path out = dir / "a_file" / "results";
  const auto t0 = std::chrono::steady_clock::now();
  // A long run: if the check came after it, this would take seconds.
  const ChildResult r = run_cli({"run", kUnicycle, "-o", out.string(), "--set", "simulation.duration=20000"},
                                fresh_dir("blocked.err"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.code == 1);
  CHECK(r.err.find("cannot write into '" + out.string() + "'") != std::string::npos);
  CHECK(seconds < 2.0);
  fs::remove_all(dir);
}

TEST_CASE("a disk that fills up mid-write is reported at that write, with the path, and leaves no file",
          "[cli][faults]") {
  // RLIMIT_FSIZE makes every write past 64 kB fail (EFBIG) as a full disk would (ENOSPC): the
  // start-up probe fits, the timeseries does not. SIGXFSZ ignored, so write() returns the error.
  const fs::path out = fresh_dir("full");
  const ChildResult r = run_cli({"run", kUnicycle, "-o", out.string(), "--set", "simulation.duration=100"},
                                fresh_dir("full.err"), [] {
                                  ::signal(SIGXFSZ, SIG_IGN);
                                  const rlimit limit{64 * 1024, 64 * 1024};
                                  ::setrlimit(RLIMIT_FSIZE, &limit);
                                });
  CHECK(r.code == 1);
  INFO(r.err);
  CHECK(r.err.find("cannot write '" + (out / "timeseries.csv").string() + "': write failed (File too large)") !=
        std::string::npos);
  CHECK(names_in(out).empty());  // neither a truncated file nor a temporary
  fs::remove_all(out);
}

TEST_CASE("table checks its output directory before running and names the file", "[cli][faults]") {
  const fs::path dir = fresh_dir("table_blocked");
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "x\n";
  const ChildResult r = run_cli({"table", kUnicycle, "--seeds", "1-2", "-o", (dir / "a_file" / "t.csv").string()},
                                fresh_dir("table_blocked.err"));
  CHECK(r.code == 1);
  CHECK(r.err.find("cannot write into '" + (dir / "a_file").string() + "'") != std::string::npos);
  // A device is never replaced by a file, even for root.
  const ChildResult dev = run_cli({"table", kUnicycle, "-o", "/dev/full"}, fresh_dir("table_dev.err"));
  CHECK(dev.code == 1);
  CHECK(dev.err.find("'/dev/full': it exists and is not a regular file") != std::string::npos);
  CHECK(fs::is_character_file("/dev/full"));
  fs::remove_all(dir);
}

TEST_CASE("a covariance that underflows to zero is recorded in the summary, and the run finishes", "[cli][faults][health]") {
  // initial_std 1e-200 squares to 0 in double: P0 = 0, not positive definite, at sample 0 only
  // (the first predict adds Q).
  const fs::path out = fresh_dir("unhealthy");
  const ChildResult r = run_cli({"run", kUnicycle, "-o", out.string(), "--set", "simulation.duration=10", "--set",
                                 "ekf.initial_std=[1e-200, 1e-200, 1e-200, 1e-200]"},
                                fresh_dir("unhealthy.err"));
  CHECK(r.code == 0);
  CHECK(r.err.find("warning: numerical health check failed (seed 1): covariance not SPD at 1 samples (first 0)") !=
        std::string::npos);
  const std::string summary = read_text(out / "summary.csv");
  const std::string header = summary.substr(0, summary.find('\n'));
  const std::string row = summary.substr(summary.find('\n') + 1);
  auto field = [](const std::string& line, const std::string& name, const std::string& head) {
    std::vector<std::string> names, values;
    std::stringstream h(head), v(line);
    for (std::string f; std::getline(h, f, ',');) names.push_back(f);
    for (std::string f; std::getline(v, f, ',');) values.push_back(f);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return values.at(i);
    return std::string("missing");
  };
  CHECK(field(row, "health_ok", header) == "0");
  CHECK(field(row, "health_covariance_failures", header) == "1");
  CHECK(field(row, "health_first_covariance_failure_step", header) == "0");
  fs::remove_all(out);
}
