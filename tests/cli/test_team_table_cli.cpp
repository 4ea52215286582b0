// `obs_track table` of teams (src/cli/team_table.hpp): each run is `obs_track run`'s, the
// statistics are those of the runs' rows, and what a team's table cannot hold is refused.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/report/column_stats.hpp"

using namespace obs_track;
using Catch::Matchers::Contains;

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A CSV as rows of column -> text.
std::vector<std::map<std::string, std::string>> read_rows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = fields(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = fields(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = i < f.size() ? f[i] : "";
    rows.push_back(std::move(row));
  }
  return rows;
}

bool clock(const std::string& name) {
  for (const char* c : {"wall_time_s", "controller_time_s", "controller_time_per_step_us"})
    if (name.size() >= std::strlen(c) && name.compare(name.size() - std::strlen(c), std::string::npos, c) == 0)
      return true;
  return false;
}

}  // namespace

TEST_CASE("table of a team: every run is obs_track run's, the statistics are its rows'", "[cli][team]") {
  const std::filesystem::path dir = test::scratch("team_table");
  const std::string set = " --set simulation.duration=250";  // beyond scores.settle_time: the errors are numbers
  const std::string team = "scenarios/localization/three_trackers.yaml";
  const test::CliResult t = test::cli("table " + team + " --seeds 1-3 -j 2" + set + " -o '" + (dir / "t.csv").string() +
                                      "' --runs '" + (dir / "r.csv").string() + "' --markdown '" +
                                      (dir / "t.md").string() + "'");
  INFO(t.err);
  REQUIRE(t.code == 0);
  CHECK_THAT(t.out, Contains("| target_err_mean_m |"));
  const auto runs = read_rows(dir / "r.csv");
  REQUIRE(runs.size() == 3);
  // Seed 2's row is obs_track run's summary.csv, column for column (but the clocks).
  const test::CliResult r = test::cli("run " + team + " --seed 2" + set + " -o '" + (dir / "run").string() + "'");
  REQUIRE(r.code == 0);
  const auto summary = read_rows(dir / "run" / "summary.csv");
  REQUIRE(summary.size() == 1);
  std::size_t compared = 0;
  for (const auto& [name, text] : runs[1]) {
    if (name == "scenario" || clock(name)) continue;
    INFO(name);
    REQUIRE(summary[0].count(name) == 1);
    CHECK(summary[0].at(name) == text);
    ++compared;
  }
  CHECK(compared > 100);  // the team's columns and three trackers' metrics
  // The table's statistics of a column are those of the runs' values (which the CSV prints to 12
  // digits: within 1e-10 relative).
  const auto table = read_rows(dir / "t.csv");
  REQUIRE(table.size() == 1);
  for (const std::string name : {"target_err_mean_m", "messages_sent", "tracker3_target_err_final_m"}) {
    INFO(name);
    std::vector<double> values;
    for (const auto& run : runs) values.push_back(std::stod(run.at(name)));
    const ColumnStats expected = column_stats(values);
    CHECK(std::stod(table[0].at(name + "_mean")) == Approx(expected.mean).epsilon(1e-10));
    CHECK(std::stod(table[0].at(name + "_max")) == Approx(expected.max).epsilon(1e-10));
  }
  // A team of three has no fourth tracker's columns.
  CHECK(table[0].count("tracker4_target_err_mean_m_mean") == 0);
  CHECK(table[0].at("runs_failed") == "0");
  CHECK(std::filesystem::exists(dir / "t.md"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("table of teams of two sizes: the smaller team's missing tracker's columns are nan", "[cli][team]") {
  const std::filesystem::path dir = test::scratch("team_table_sizes");
  std::filesystem::create_directories(dir);
  const std::filesystem::path two = dir / "two.yaml";
  std::ofstream(two) << "schema_version: 1\nsimulation:\n  duration: 20\ntrackers:\n"
                        "  - initial:\n      relative_position: [0, -50]\n"
                        "  - initial:\n      relative_position: [40, 0]\n";
  const test::CliResult t =
      test::cli("table scenarios/localization/three_trackers.yaml '" + two.string() +
                "' --set simulation.duration=20 --seeds 1-2 -o '" + (dir / "t.csv").string() + "'");
  INFO(t.err);
  REQUIRE(t.code == 0);
  const auto table = read_rows(dir / "t.csv");
  REQUIRE(table.size() == 2);
  CHECK(table[0].at("trackers_mean") == "3");
  CHECK(table[1].at("trackers_mean") == "2");
  CHECK(table[0].at("tracker3_est_err_mean_m_mean") != "nan");
  CHECK(table[1].at("tracker3_est_err_mean_m_mean") == "nan");
  CHECK(table[1].at("tracker2_est_err_mean_m_mean") != "nan");
  std::filesystem::remove_all(dir);
}

TEST_CASE("table refuses a team beside a single tracker, and a team's claims or paper", "[cli][team]") {
  const std::string team = "scenarios/localization/three_trackers.yaml";
  const std::filesystem::path dir = test::scratch("team_table_refused");
  const std::string out = " -o '" + (dir / "t.csv").string() + "'";
  const test::CliResult mixed = test::cli("table " + team + " scenarios/paper/table1/state_cbf.yaml" + out);
  CHECK(mixed.code == 2);
  CHECK_THAT(mixed.err, Contains("teams (scenarios with trackers:) and single trackers in separate calls"));
  const test::CliResult claims = test::cli("table " + team + out + " --claims '" + (dir / "c.csv").string() + "'");
  CHECK(claims.code == 2);
  CHECK_THAT(claims.err, Contains("--claims: a team's table has no claims"));
  CHECK_FALSE(std::filesystem::exists(dir / "t.csv"));
  std::filesystem::remove_all(dir);
}
