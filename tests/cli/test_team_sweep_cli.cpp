// obs_track sweep and collect over teams (scenarios with trackers:, docs/model/teams.md): each
// run's team files, runs.csv and aggregate.csv laid out by the team's columns, a run reproduced
// alone, independence of -j and of sharding, teams of different sizes in one sweep, resume, and
// a sweep without timeseries. Runs are short (simulation.duration via set) to keep this fast.

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using obs_track::test::cli;
using obs_track::test::CliResult;
using obs_track::test::scratch;
using obs_track::test::slurp;
using Row = std::map<std::string, std::string>;

std::vector<Row> rows_of(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = obs_track::sweep::split_csv_line(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = obs_track::sweep::split_csv_line(line);
    REQUIRE(f.size() == header.size());
    Row r;
    for (std::size_t i = 0; i < f.size(); ++i) r[header[i]] = f[i];
    rows.push_back(r);
  }
  return rows;
}

// A column that depends on the clock: the team's wall time, or a tracker's clock columns.
bool clock_column(const std::string& name) {
  if (name == "wall_time_s") return true;
  for (const obs_track::MetricColumn& c : obs_track::metric_columns())
    if (c.clock_dependent() && (name == c.name || name.ends_with(std::string("_") + c.name))) return true;
  return false;
}

// Rows without the clock columns and those named in `skip`.
std::vector<Row> comparable(std::vector<Row> rows, const std::vector<std::string>& skip = {}) {
  for (Row& r : rows)
    for (auto it = r.begin(); it != r.end();)
      it = clock_column(it->first) || std::find(skip.begin(), skip.end(), it->first) != skip.end() ? r.erase(it)
                                                                                                    : std::next(it);
  return rows;
}

fs::path team_sweep(const fs::path& dir, const std::string& seeds, const std::string& axes, bool timeseries = true) {
  fs::create_directories(dir);
  const fs::path p = dir / "sweep.yaml";
  std::ofstream(p) << "sweep_version: 1\nname: team_sweep\n"
                   << "base: " << obs_track::test::source_path("scenarios/localization/three_trackers.yaml") << "\n"
                   << "seeds: " << seeds << "\n"
                   << (timeseries ? "" : "timeseries: false\n") << "set: {simulation.duration: 20}\naxes:\n"
                   << axes;
  return p;
}

}  // namespace

TEST_CASE("sweep of teams: each run's team files, runs.csv and aggregate.csv of the team's columns, a run alone",
          "[sweep_cli][team]") {
  const fs::path dir = scratch("team_sweep_basic");
  const fs::path file = team_sweep(dir, "1-2", "  - team.link.dropout: [0, 0.5]\n");
  const CliResult r = cli("sweep " + file.string() + " -o " + (dir / "out").string() + " -j 2");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string runs = slurp(dir / "out" / "runs.csv");
  CHECK(runs.rfind("run,name,status,error,team.link.dropout,replicate,scenario,estimation,fusion,seed,trackers,"
                   "target_err_mean_m,",
                   0) == 0);
  CHECK(runs.find(",tracker3_est_err_max_m,") != std::string::npos);
  CHECK(runs.find(",tracker4_") == std::string::npos);
  const std::vector<Row> rows = rows_of(runs);
  REQUIRE(rows.size() == 4);
  for (const Row& row : rows) {
    CHECK(row.at("status") == "ok");
    CHECK(row.at("estimation") == "distributed");
    CHECK(row.at("trackers") == "3");
    for (const char* f : {"summary.csv", "timeseries.csv", "trackers.csv", "scenario.yaml", "result.csv"})
      CHECK(fs::exists(dir / "out" / row.at("name") / f));
  }
  // The link's dropout does what it says: nothing lost without it, messages lost with it.
  CHECK(rows[0].at("messages_lost") == "0");
  CHECK(std::stod(rows[3].at("messages_lost")) > 0);
  const std::vector<Row> aggregate = rows_of(slurp(dir / "out" / "aggregate.csv"));
  REQUIRE(aggregate.size() == 2);
  CHECK(aggregate[0].at("runs") == "2");
  CHECK(aggregate[0].at("trackers_mean") == "3");
  CHECK(aggregate[0].at("messages_lost_max") == "0");
  CHECK(std::stod(aggregate[1].at("messages_lost_min")) > 0);
  CHECK(aggregate[1].count("tracker3_target_err_final_m_ci95_hi") == 1);

  // Run 3 again by itself from its resolved scenario: its summary but for the clock, and runs.csv's
  // row holds the same numbers.
  const fs::path run_dir = dir / "out" / rows[3].at("name");
  REQUIRE(cli("run " + (run_dir / "scenario.yaml").string() + " -o " + (dir / "alone").string()).code == 0);
  const std::vector<Row> alone = comparable(rows_of(slurp(dir / "alone" / "summary.csv")), {"scenario"});
  CHECK(alone == comparable(rows_of(slurp(run_dir / "summary.csv")), {"scenario"}));
  CHECK(slurp(dir / "alone" / "trackers.csv") == slurp(run_dir / "trackers.csv"));
  CHECK(slurp(dir / "alone" / "timeseries.csv") == slurp(run_dir / "timeseries.csv"));
  for (const auto& [column, value] : alone.front()) {
    if (!rows[3].count(column)) continue;  // a tracker's labels, in its summary only
    INFO(column);
    CHECK(rows[3].at(column) == value);
  }
  fs::remove_all(dir);
}

TEST_CASE("sweep of teams: runs.csv does not depend on -j or on sharding", "[sweep_cli][team]") {
  const fs::path dir = scratch("team_sweep_shards");
  const fs::path file = team_sweep(dir, "1-3", "  - noise.range_std: [0.5, 1]\n", false);
  REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "j1").string() + " -j 1").code == 0);
  for (const char* shard : {"2/2", "1/2"})
    REQUIRE(cli("sweep " + file.string() + " -o " + (dir / "sh").string() + " --shard " + shard + " -j 2").code == 0);
  REQUIRE(cli("collect " + (dir / "sh").string()).code == 0);
  const std::vector<Row> j1 = comparable(rows_of(slurp(dir / "j1" / "runs.csv")));
  REQUIRE(j1.size() == 6);
  CHECK(comparable(rows_of(slurp(dir / "sh" / "runs.csv"))) == j1);
  CHECK(slurp(dir / "sh" / "aggregate.csv").size() > 0);
  // timeseries: false keeps a team's summary, and neither of its per-sample files.
  const fs::path run_dir = dir / "j1" / rows_of(slurp(dir / "j1" / "runs.csv")).front().at("name");
  CHECK(fs::exists(run_dir / "summary.csv"));
  CHECK_FALSE(fs::exists(run_dir / "timeseries.csv"));
  CHECK_FALSE(fs::exists(run_dir / "trackers.csv"));
  fs::remove_all(dir);
}

TEST_CASE("sweep of teams of different sizes: the smaller team's tracker columns are nan, a resume redoes "
          "what does not count",
          "[sweep_cli][team]") {
  const fs::path dir = scratch("team_sweep_sizes");
  // N = 1 and N = 2 through the trackers list itself, a value per grid point.
  const fs::path file = team_sweep(dir, "1-2",
                                   "  - trackers:\n"
                                   "      - [{hears: [], follows: []}]\n"
                                   "      - [{hears: [2], follows: [2]}, {hears: [1], follows: [1], initial: "
                                   "{relative_position: [0, 30], heading: -1.5707963267948966}}]\n");
  const std::string out = (dir / "out").string();
  const CliResult r = cli("sweep " + file.string() + " -o " + out + " -j 2");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string plan = slurp(dir / "out" / "plan.csv");
  CHECK(plan.rfind("run,name,group,seed,scenario_hash,team_size,trackers,replicate\n", 0) == 0);
  const std::string runs = slurp(dir / "out" / "runs.csv");
  const std::vector<Row> rows = rows_of(runs);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].at("trackers") == "1");
  CHECK(rows[0].at("separation_min_m") == "nan");
  CHECK(rows[0].at("tracker2_est_err_mean_m") == "nan");
  CHECK(rows[2].at("trackers") == "2");
  CHECK(std::stod(rows[2].at("tracker2_est_err_mean_m")) > 0);
  CHECK(std::stod(rows[2].at("separation_min_m")) > 0);
  const std::vector<Row> aggregate = rows_of(slurp(dir / "out" / "aggregate.csv"));
  REQUIRE(aggregate.size() == 2);
  CHECK(aggregate[0].at("trackers_mean") == "1");
  CHECK(aggregate[0].at("tracker2_est_err_mean_m_mean") == "nan");
  CHECK(aggregate[1].at("trackers_mean") == "2");
  CHECK(std::stod(aggregate[1].at("tracker2_est_err_mean_m_mean")) > 0);

  // A result that does not count: one gone, one whose one-tracker row claims a second tracker.
  fs::remove(dir / "out" / rows[1].at("name") / "result.csv");
  const fs::path edited = dir / "out" / rows[0].at("name") / "result.csv";
  std::string text = slurp(edited);
  const std::string head = text.substr(0, text.find('\n') + 1);
  const std::vector<std::string> names = obs_track::sweep::split_csv_line(head.substr(0, head.size() - 1));
  const std::size_t column =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "tracker2_est_err_mean_m") - names.begin());
  std::string row = text.substr(head.size(), text.find('\n', head.size()) - head.size());
  std::vector<std::string> fields = obs_track::sweep::split_csv_line(row);
  REQUIRE(column < fields.size());
  fields[column] = "1.5";
  std::string joined;
  for (std::size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + obs_track::io::csv_field(fields[i]);
  text.replace(head.size(), row.size(), joined);
  std::ofstream(edited) << text;
  const CliResult again = cli("sweep " + file.string() + " -o " + out + " -j 2");
  INFO(again.err);
  REQUIRE(again.code == 0);
  CHECK_THAT(again.err, Catch::Contains("tracker2_est_err_mean_m: expected nan (the team has 1 trackers)"));
  CHECK_THAT(again.err, Catch::Contains("the run is done again"));
  CHECK(comparable(rows_of(slurp(dir / "out" / "runs.csv"))) == comparable(rows));
  fs::remove_all(dir);
}
