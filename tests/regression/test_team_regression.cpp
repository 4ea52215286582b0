// Regression test of the target-localization setup's three-tracker case
// (scenarios/localization/three_trackers.yaml, docs/model/teams.md).
//
// 1. Golden numbers for seed 1 (tests/golden/team_seed1.csv, the summary.csv of `obs_track run
//    scenarios/localization/three_trackers.yaml --seed 1`; scripts/rebaseline.sh regenerates it),
//    every result column, relative tolerance 1e-6.
// 2. The setup's own figure: its authors' code gives each tracker a mean E_loc over t >= 200 s of
//    about 0.3 m on seed 1, about half the single tracker's. Over seeds 1-20 each tracker's mean
//    target_err_mean_m must lie within 25 % of 0.3, and the team's below the one-tracker case's.

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/team_writer.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/team_record.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

bool is_clock(const std::string& column) {
  return column.ends_with("wall_time_s") || column.ends_with("controller_time_s") ||
         column.ends_with("controller_time_per_step_us") || column.ends_with("integrator_steps");
}

}  // namespace

TEST_CASE("the three-tracker localization case, seed 1, matches the golden numbers", "[regression][team]") {
  std::ifstream in(test::source_path("tests/golden/team_seed1.csv"));
  REQUIRE(in.good());
  std::string header, values;
  std::getline(in, header);
  std::getline(in, values);
  Scenario sc = io::load_scenario(test::source_path("scenarios/localization/three_trackers.yaml"));
  sc.noise.seed = 1;
  DiscardingTeamSink sink;
  const TeamResult result = run_team(sc, sink);
  const std::vector<std::string> golden_names = split(header), golden = split(values);
  const std::vector<std::string> names = split(io::team_summary_header(result).substr(0, io::team_summary_header(result).size() - 1));
  const std::string line = io::team_summary_line("x", 1, result);
  const std::vector<std::string> now = split(line.substr(0, line.size() - 1));
  REQUIRE(names.size() == now.size());
  std::map<std::string, std::string> current;
  for (std::size_t i = 0; i < names.size(); ++i) current[names[i]] = now[i];
  std::size_t checked = 0;
  for (std::size_t i = 1; i < golden_names.size(); ++i) {
    const std::string& column = golden_names[i];
    INFO("column " << column);
    REQUIRE(current.count(column) == 1);
    if (is_clock(column) || column.find("health_") != std::string::npos) continue;
    const std::string& want = golden[i];
    const std::string& got = current[column];
    char* end = nullptr;
    const double w = std::strtod(want.c_str(), &end);
    if (end == want.c_str() || want == "nan") {
      REQUIRE(got == want);  // a label, or NaN
    } else {
      REQUIRE(std::stod(got) == Approx(w).epsilon(1e-6).margin(1e-9));
    }
    ++checked;
  }
  CHECK(checked > 250);
}

TEST_CASE("the three-tracker case over 20 seeds: each tracker within 25 % of the setup's E_loc, the team better than one", "[regression][team]") {
  const Scenario base = io::load_scenario(test::source_path("scenarios/localization/three_trackers.yaml"));
  std::vector<double> sums(3, 0.0);
  double separation = 1e9;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario sc = base;
    sc.noise.seed = seed;
    DiscardingTeamSink sink;
    const TeamResult r = run_team(sc, sink);
    for (std::size_t i = 0; i < 3; ++i) {
      sums[i] += r.trackers[i].metrics.target_err_mean_m;
      CHECK(r.trackers[i].metrics.target_err_final_m < 2.0);  // converged
    }
    separation = std::min(separation, r.metrics.separation_min_m);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const double mean = sums[i] / 20.0;
    INFO("tracker " << i + 1 << " mean target_err_mean_m over seeds 1-20: " << mean);
    CHECK(mean >= 0.75 * 0.3);
    CHECK(mean <= 1.25 * 0.3);
  }
  // The single tracker's 20-seed mean (test_localization_regression.cpp) is 0.645: the team's
  // trackers are at least a third better.
  const Scenario one = io::load_scenario(test::source_path("scenarios/localization/one_tracker.yaml"));
  std::vector<Scenario> runs;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    runs.push_back(one);
    runs.back().noise.seed = seed;
  }
  double single = 0.0;
  for (const BatchOutcome& o : run_batch(runs, 0)) single += o.metrics->target_err_mean_m / 20.0;
  for (double s : sums) CHECK(s / 20.0 < single / 1.5);
  CHECK(separation > 10.0);  // the three stay spread on the circle
}
