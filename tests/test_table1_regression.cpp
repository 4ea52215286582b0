// Regression test of paper Table I (unicycle).
//
// 1. Golden numbers: every summary metric of the four cases for seed 1 against the values this
//    code produced when the golden file was made (tests/golden/table1_seed1.csv, written by
//    `obs_track table scenarios/paper/table1/{state_nocbf,output_nocbf,state_cbf,output_cbf}.yaml
//    --seeds 1 -o tests/golden/table1_seed1.csv`). Tolerance: relative 1e-6 (absolute 1e-9
//    near zero). The run is deterministic, so on one build the numbers agree to the last bit;
//    the tolerance only admits other compilers' rounding of libm.
// 2. The paper's qualitative claims C1-C4 (SCENARIOS.md §4) on a Monte Carlo of 40 seeds,
//    asserted as pass rates with floors. Per seed they cannot all hold: C1 and C3 fail together
//    on the seeds where the estimate converges before the tracker reaches the target, so no
//    runaway starts (about a fifth of the seeds, by the physics of SCENARIOS.md §1).
//    Observed when the floors were set (seeds 1-40): C1 31/40, C2 36/40, C3 31/40, C4 40/40.
//    Seeds 1-100: C1 75, C2 89, C3 75, C4 100 (independent implementation: 79, 92, 79, 100).

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/paper_claims.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

const std::vector<std::string> kCases = {"state_nocbf", "output_nocbf", "state_cbf", "output_cbf"};

std::string case_path(const std::string& name) { return "scenarios/paper/table1/" + name + ".yaml"; }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

// scenario path -> column -> value, from a table CSV.
std::map<std::string, std::map<std::string, double>> read_table(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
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

Scenario load_case(const std::string& name) { return io::load_scenario(test::source_path(case_path(name))); }

}  // namespace

TEST_CASE("Table I seed 1 matches the golden numbers", "[regression][table1]") {
  const auto golden = read_table(test::source_path("tests/golden/table1_seed1.csv"));
  for (const std::string& name : kCases) {
    INFO("case " << name);
    REQUIRE(golden.count(case_path(name)) == 1);
    const auto& expected = golden.at(case_path(name));
    Scenario sc = load_case(name);
    sc.noise.seed = 1;
    const RunMetrics m = compute_metrics(run_closed_loop(sc));
    for (const MetricColumn& c : metric_columns()) {
      const std::string column = c.name;
      if (column == "wall_time_s" || column == "integrator_steps") continue;  // machine-dependent / not a result
      INFO("metric " << column);
      REQUIRE(m.*(c.member) == Approx(expected.at(column + "_mean")).epsilon(1e-6).margin(1e-9));
    }
  }
}

TEST_CASE("Table I claims hold at the stated rates over 40 seeds", "[regression][table1][claims]") {
  const int seeds = 40;
  std::vector<Scenario> runs;
  for (const std::string& name : kCases) {
    const Scenario base = load_case(name);
    for (int s = 1; s <= seeds; ++s) {
      runs.push_back(base);
      runs.back().noise.seed = static_cast<std::uint64_t>(s);
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  auto metrics = [&](int c, int s) {
    const BatchOutcome& o = out[static_cast<std::size_t>(c * seeds + s)];
    REQUIRE(o.metrics.has_value());
    return *o.metrics;
  };
  std::map<std::string, int> passed;
  for (int s = 0; s < seeds; ++s) {
    const TableCases cases{metrics(0, s), metrics(1, s), metrics(2, s), metrics(3, s)};
    for (const Claim& c : unicycle_claims()) passed[c.id] += c.holds(cases) ? 1 : 0;

    // Per seed, what must always hold: the barrier keeps OC's tracking bounded and its
    // observability well above SN's (CBF raises the score), and SN tracks best.
    REQUIRE(cases.oc.track_err_max_m <= 1.05 * std::sqrt(10.0));
    REQUIRE(cases.oc.obs_score_s > 2.0 * cases.sn.obs_score_s);
    REQUIRE(cases.sc.obs_score_s > 2.0 * cases.sn.obs_score_s);
  }
  INFO("C1 " << passed["C1"] << " C2 " << passed["C2"] << " C3 " << passed["C3"] << " C4 " << passed["C4"]
             << " C5 " << passed["C5"] << " of " << seeds);
  // Floors: a little below the observed rates (31, 36, 31, 40 of 40), far above chance.
  CHECK(passed["C1"] >= 26);  // 65 %
  CHECK(passed["C2"] >= 32);  // 80 %
  CHECK(passed["C3"] >= 26);  // 65 %
  CHECK(passed["C4"] >= 38);  // 95 %
  // C5 fails on (nearly) every seed with a physical range sensor; see SCENARIOS.md §4.
  CHECK(passed["C5"] <= 4);
}
