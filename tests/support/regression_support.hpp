#pragma once
// Shared pieces of the table regressions: the golden-file reader, the seed-1 comparison and the
// Monte Carlo over the four cases of a table.

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/paper_claims.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "test_support.hpp"

namespace obs_track::test {

// The four cases in claim order: SN, ON, SC, OC.
inline const std::vector<std::string> kTableCases = {"state_nocbf", "output_nocbf", "state_cbf", "output_cbf"};

// A paper table's name ("table1": scenarios/paper/table1/) or a folder of the same four cases
// ("scenarios/auv").
inline std::string case_path(const std::string& table, const std::string& name) {
  const std::string dir = table.rfind("scenarios/", 0) == 0 ? table : "scenarios/paper/" + table;
  return dir + "/" + name + ".yaml";
}

inline Scenario load_case(const std::string& table, const std::string& name) {
  return io::load_scenario(source_path(case_path(table, name)));
}

// scenario path -> column -> value, from an `obs_track table` CSV.
inline std::map<std::string, std::map<std::string, double>> read_table_csv(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  std::map<std::string, std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    const auto f = split(line);
    for (std::size_t i = 2; i < f.size(); ++i) rows[f[0]][header[i]] = std::stod(f[i]);
  }
  return rows;
}

// Every summary metric of the given scenarios for seed 1 against a golden `obs_track table`
// CSV (relative 1e-6, absolute 1e-9 near zero), skipping what is not a result (the clock-dependent
// columns, integrator steps), the health_* checks (test_run_health.cpp asserts them directly) and
// columns added after the golden file was written (they are new results, not changes to old
// ones); every column of the golden file must still be checked.
inline void check_golden(const std::string& golden_file, const std::vector<std::string>& scenario_paths) {
  const auto golden = read_table_csv(source_path(golden_file));
  for (const std::string& path : scenario_paths) {
    INFO("scenario " << path);
    REQUIRE(golden.count(path) == 1);
    const auto& expected = golden.at(path);
    Scenario sc = io::load_scenario(source_path(path));
    sc.noise.seed = 1;
    // A golden run that was lost (runs_failed 1, its metrics written as zeros by the table) must
    // still be lost to the integrator: the table has no column for where, so this guard is
    // weaker than the others' bits (the 100-seed count of lost runs is a statistical guard).
    if (expected.count("runs_failed") == 1 && expected.at("runs_failed") == 1.0) {
      std::string error;
      try {
        run_closed_loop(sc);
      } catch (const std::exception& e) {
        error = e.what();
      }
      INFO("error " << error);
      REQUIRE(error.find("integrator failure") != std::string::npos);
      continue;
    }
    const RunMetrics m = compute_metrics(run_closed_loop(sc));
    std::size_t checked = 0, golden_columns = 0;
    for (const MetricColumn& c : metric_columns()) {
      const std::string column = c.name;
      if (expected.count(column + "_mean") == 0) continue;
      ++golden_columns;
      if (c.kind != ColumnKind::result) continue;
      INFO("metric " << column);
      const double want = expected.at(column + "_mean");
      if (std::isnan(want)) {
        REQUIRE(std::isnan(c.of(m)));  // a barrier the scenario does not have
      } else {
        REQUIRE(c.of(m) == Approx(want).epsilon(1e-6).margin(1e-9));
      }
      ++checked;
    }
    // Every "<column>_mean" of the golden file is a column we know.
    std::size_t means = 0;
    for (const auto& [name, value] : expected) means += name.ends_with("_mean") ? 1 : 0;
    REQUIRE(means == golden_columns);
    REQUIRE(checked > 0);
  }
}

// The four cases of a paper table for seed 1 against tests/golden/<table>_seed1.csv.
inline void check_seed1_golden(const std::string& table) {
  std::vector<std::string> paths;
  for (const std::string& name : kTableCases) paths.push_back(case_path(table, name));
  check_golden("tests/golden/" + table + "_seed1.csv", paths);
}

// The four cases over seeds 1..seeds, on all cores.
inline std::vector<TableCases> monte_carlo(const std::string& table, int seeds) {
  std::vector<Scenario> runs;
  for (const std::string& name : kTableCases) {
    const Scenario base = load_case(table, name);
    for (int s = 1; s <= seeds; ++s) {
      runs.push_back(base);
      runs.back().noise.seed = static_cast<std::uint64_t>(s);
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  auto metrics = [&](int c, int s) {
    const BatchOutcome& o = out[static_cast<std::size_t>(c * seeds + s)];
    INFO(o.error);
    REQUIRE(o.metrics.has_value());
    return *o.metrics;
  };
  std::vector<TableCases> cases;
  for (int s = 0; s < seeds; ++s) cases.push_back({metrics(0, s), metrics(1, s), metrics(2, s), metrics(3, s)});
  return cases;
}

inline std::map<std::string, int> pass_counts(const std::vector<TableCases>& cases, const std::vector<Claim>& claims) {
  std::map<std::string, int> passed;
  for (const Claim& c : claims) passed[c.id] = 0;
  for (const TableCases& t : cases)
    for (const Claim& c : claims) passed[c.id] += c.holds(t) ? 1 : 0;
  return passed;
}

}  // namespace obs_track::test
