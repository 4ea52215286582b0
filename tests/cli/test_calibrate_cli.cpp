// obs_track calibrate end to end: a tiny search (3 evaluations of 2 scenarios over 2 seeds,
// 10 s runs), its files' shape, and the same log twice.

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using obs_track::test::cli;
using obs_track::test::scratch;
using obs_track::test::slurp;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::size_t fields(const std::string& line) { return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1; }

// Every line without its last field (wall_time_s, the clock's).
std::string without_wall_time(const std::string& text) {
  std::string out;
  for (const std::string& line : lines_of(text)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace

TEST_CASE("obs_track calibrate: a tiny search writes its log, and the same file gives the same log", "[cli][calibration]") {
  const fs::path dir = scratch("calibrate");
  fs::create_directories(dir);
  const std::string t1 = obs_track::test::source_path("scenarios/paper/table1/");
  const fs::path spec = dir / "tiny.yaml";
  std::ofstream(spec) << "calibration_version: 1\n"
                         "paper: " << t1 << "paper.csv\n"
                         "scenarios: [" << t1 << "state_nocbf.yaml, " << t1 << "output_cbf.yaml]\n"
                         "seeds: 1-2\n"
                         "set: {simulation.duration: 10}\n"
                         "search: {algorithm: sbplx, max_evaluations: 3}\n"
                         "parameters:\n"
                         "  - {key: noise.heading_std, min: 0.002, max: 0.2, scale: log, start: 0.02}\n"
                         "  - {key: ekf.process_std, name: q_scale, factor_of: [0.003, 0.003, 0.01, 0.005],\n"
                         "     min: 0.1, max: 10, scale: log, start: 1}\n";
  const auto first = cli("calibrate '" + spec.string() + "' -o '" + (dir / "a").string() + "' -j 2");
  INFO(first.err);
  REQUIRE(first.code == 0);
  const auto second = cli("calibrate '" + spec.string() + "' -o '" + (dir / "b").string() + "' -j 1");
  REQUIRE(second.code == 0);

  const std::string log = slurp(dir / "a" / "evaluations.csv");
  const auto rows = lines_of(log);
  REQUIRE(rows.size() == 4);  // header and 3 evaluations
  // evaluation, 2 parameters, 2 scenarios x 6 columns, runs_failed, distance, wall_time_s
  CHECK(rows[0].rfind("evaluation,noise.heading_std,q_scale,table1/state_nocbf:est_err_max_m,", 0) == 0);
  CHECK(rows[0].size() > 30);
  CHECK(rows[0].substr(rows[0].size() - 32) == "runs_failed,distance,wall_time_s");
  for (const std::string& r : rows) CHECK(fields(r) == 1 + 2 + 12 + 3);
  CHECK(rows[1].rfind("1,0.02,1,", 0) == 0);  // the first point is the start, exactly
  // Every column but the wall time is the same from run to run (-j 2 and -j 1 too).
  CHECK(without_wall_time(log) == without_wall_time(slurp(dir / "b" / "evaluations.csv")));
  for (const char* f : {"cells.csv", "best.csv", "summary.csv"}) CHECK(fs::exists(dir / "a" / f));
  CHECK(slurp(dir / "a" / "cells.csv") == slurp(dir / "b" / "cells.csv"));
  CHECK(slurp(dir / "a" / "best.csv") == slurp(dir / "b" / "best.csv"));
  CHECK(lines_of(slurp(dir / "a" / "cells.csv")).size() == 1 + 12);
  CHECK(lines_of(slurp(dir / "a" / "best.csv")).size() == 1 + 2);

  // --resume: a longer search over the same directory takes the 3 logged evaluations from the log
  // and runs only the rest, to the same log as a search that ran all 5.
  const auto resumed = cli("calibrate '" + spec.string() + "' -o '" + (dir / "a").string() + "' --resume --max-evaluations 5");
  REQUIRE(resumed.code == 0);
  CHECK(resumed.err.find("resuming from 3 logged evaluations") != std::string::npos);
  const auto fresh = cli("calibrate '" + spec.string() + "' -o '" + (dir / "c").string() + "' --max-evaluations 5");
  REQUIRE(fresh.code == 0);
  CHECK(lines_of(slurp(dir / "a" / "evaluations.csv")).size() == 6);
  CHECK(without_wall_time(slurp(dir / "a" / "evaluations.csv")) == without_wall_time(slurp(dir / "c" / "evaluations.csv")));
  CHECK(slurp(dir / "a" / "best.csv") == slurp(dir / "c" / "best.csv"));
  fs::remove_all(dir);
}

TEST_CASE("obs_track calibrate: a bad file is refused before any run, one located line a problem", "[cli][calibration]") {
  const fs::path dir = scratch("calibrate_bad");
  fs::create_directories(dir);
  const fs::path spec = dir / "bad.yaml";
  std::ofstream(spec) << "calibration_version: 1\npaper: nowhere.csv\nscenarios: [x.yaml]\nseeds: 1-2\nalgoritm: sbplx\n";
  const auto r = cli("calibrate '" + spec.string() + "' -o '" + (dir / "out").string() + "'");
  CHECK(r.code == 2);
  CHECK(r.err.find("bad.yaml:5:1: unknown key 'algoritm'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}
