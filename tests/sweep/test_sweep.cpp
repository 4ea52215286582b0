// The sweep library: sweep files and their errors, run enumeration, names, seeds, shards,
// statistics.

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "obs_track/vehicles/unicycle/unicycle_part.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sweep/aggregate.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/io/sweep_file.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace obs_track;
using namespace obs_track::sweep;

namespace {

fs::path write_sweep(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / ("obs_track_sweep_unit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << "sweep_version: 1\nbase: " << test::source_path("scenarios/paper/table1/output_cbf.yaml")
                   << "\n" << body;
  return p;
}

std::vector<std::string> errors_of(const fs::path& p) {
  try {
    plan_sweep(load_sweep_spec(p.string()), {});
  } catch (const io::ScenarioError& e) {
    return e.errors();
  }
  return {};
}

bool any_contains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("axes are crossed in order, zipped keys vary together, seeds fastest", "[sweep]") {
  const fs::path p = write_sweep("grid.yaml",
                                 "seeds: 3-4\n"
                                 "axes:\n"
                                 "  - noise.range_std: [0.1, 0.2, 0.4]\n"
                                 "  - zip: {filter.type: [none, cbf], filter.gamma: [0.1, 0.3]}\n");
  const SweepPlan plan = plan_sweep(load_sweep_spec(p.string()), {});
  REQUIRE(plan.runs.size() == 12);
  REQUIRE(plan.groups.size() == 6);
  CHECK(plan.keys == std::vector<std::string>{"noise.range_std", "filter.type", "filter.gamma"});
  CHECK(plan.group_values[3] == std::vector<std::string>{"0.2", "cbf", "0.3"});
  CHECK(obs_track::spec_of<obs_track::UnicyclePart>(plan.groups[3]).noise.range_std == 0.2);
  CHECK(plan.groups[3].filter == FilterKind::cbf);
  CHECK(plan.groups[3].cbf.gamma == 0.3);
  CHECK(plan.runs[7].name == "0007_range_std=0.2_type=cbf_gamma=0.3_seed=4");
  CHECK(plan.runs[7].group == 3);
  CHECK(*plan.runs[7].replicate == 4);
  // Common random numbers: a replicate has the same seed at every grid point.
  CHECK(plan.runs[7].seed == 4);
  CHECK(run_scenario(plan, plan.runs[7]).noise.seed == 4);
  std::set<std::string> names;
  for (const PlannedRun& r : plan.runs) names.insert(r.name);
  CHECK(names.size() == plan.runs.size());
}

TEST_CASE("per-run seeds depend on the base seed and the run's values only", "[sweep]") {
  const std::vector<std::string> keys{"noise.range_std"};
  const auto a = derive_run_seed(SeedMode::per_run, 1, 5, keys, {"0.1"});
  CHECK(a == derive_run_seed(SeedMode::per_run, 1, 5, keys, {"0.1"}));
  CHECK(a != derive_run_seed(SeedMode::per_run, 1, 5, keys, {"0.2"}));
  CHECK(a != derive_run_seed(SeedMode::per_run, 1, 6, keys, {"0.1"}));
  CHECK(derive_run_seed(SeedMode::per_run, 1, std::nullopt, keys, {"0.1"}) !=
        derive_run_seed(SeedMode::per_run, 2, std::nullopt, keys, {"0.1"}));
  CHECK(derive_run_seed(SeedMode::common, 9, 5, keys, {"0.1"}) == 5);
  CHECK(derive_run_seed(SeedMode::common, 9, std::nullopt, keys, {"0.1"}) == 9);
}

TEST_CASE("sweep file problems are located one-line errors", "[sweep]") {
  struct Case {
    std::string body, expect;
  };
  const std::vector<Case> cases = {
      {"axes:\n  - noise.range_std: [0.1, -1]\n", "bad.yaml:4:28: noise.range_std: expected a number >= 0, got '-1'"},
      {"axes:\n  - filter.gama: [0.1]\n", "bad.yaml:4:19: unknown key 'filter.gama' (did you mean 'gamma'?)"},
      {"axis:\n  - filter.gamma: [0.1]\n", "bad.yaml:3:1: unknown key 'axis' (did you mean 'axes'?)"},
      {"seeds: 5-2\n", "bad.yaml:3:8: seeds: expected an integer N or a range A-B"},
      {"seeds: x\n", "seeds: expected an integer N or a range A-B"},
      {"axes:\n  - filter.gamma: 0.1\n", "axes[0].filter.gamma: expected a non-empty list of values, got '0.1'"},
      {"axes:\n  - filter.gamma: []\n", "expected a non-empty list of values"},
      {"axes:\n  - zip: {filter.type: [none, cbf], filter.gamma: [0.1]}\n", "expected lists of equal length"},
      {"axes:\n  - noise.seed: [1, 2]\n", "use 'seeds: A-B'"},
      {"axes:\n  - filter.gamma: [0.1]\n  - filter.gamma: [0.2]\n", "already set or varied"},
      {"axes:\n  - filter.gamma: [0.1, 0.1]\n", "listed twice"},
      {"axes:\n  - zip: {filter.type: [cbf, cbf], filter.gamma: [0.1, 0.1]}\n", "repeat an earlier combination"},
      {"axes:\n  - simulation.dt: [0.3]\n", "simulation.duration"},  // 250 s is no multiple of 0.3 s
      {"set: {feedback: outptu}\n", "bad.yaml:3:17: feedback: expected one of 'state', 'output'"},
      {"seed_mode: sometimes\n", "seed_mode: expected one of 'common', 'per_run'"},
      {"timeseries: yes\n", "timeseries: expected true or false"},
      {"axes: {filter.gamma: [0.1]}\n", "axes: expected a list of axes"},
  };
  for (const Case& c : cases) {
    INFO(c.body);
    const std::vector<std::string> errors = errors_of(write_sweep("bad.yaml", c.body));
    REQUIRE(!errors.empty());
    CHECK(any_contains(errors, c.expect));
    for (const std::string& e : errors) CHECK(e.find('\n') == std::string::npos);
  }
  // A missing base and a wrong version.
  const fs::path dir = write_sweep("x.yaml", "").parent_path();
  std::ofstream(dir / "v.yaml") << "sweep_version: 2\nbase: nowhere.yaml\n";
  const std::vector<std::string> errors = errors_of(dir / "v.yaml");
  CHECK(any_contains(errors, "sweep_version: expected an integer from 1 to 1, got '2'"));
}

TEST_CASE("a --set that changes a varied key is refused", "[sweep]") {
  const fs::path p = write_sweep("set.yaml", "axes:\n  - filter.gamma: [0.1, 0.2]\n");
  CHECK_THROWS_WITH(plan_sweep(load_sweep_spec(p.string()), {"filter.gamma=0.3"}),
                    Catch::Contains("is varied by the sweep"));
}

TEST_CASE("plan.csv reads back into the same plan", "[sweep]") {
  const fs::path p = write_sweep("rt.yaml", "seeds: 1-3\nseed_mode: per_run\naxes:\n  - initial.relative_position: [[3, 1], [2, 2]]\n");
  const SweepPlan plan = plan_sweep(load_sweep_spec(p.string()), {});
  const std::string text = plan_csv(plan);
  const SweepPlan back = parse_plan_csv(text);
  CHECK(plan_csv(back) == text);
  CHECK(back.group_values == plan.group_values);
  CHECK(plan.runs[0].seed != plan.runs[3].seed);  // per_run: the grid points differ in noise
}

TEST_CASE("a value in block style is its flow-style text, and a team's plan.csv reads back", "[sweep]") {
  const fs::path flow = write_sweep("flow.yaml", "axes:\n  - initial.relative_position: [[3, 1], [2, 2]]\n");
  const fs::path block = write_sweep("block.yaml", "axes:\n  - initial.relative_position:\n      - - 3\n        - 1\n"
                                                   "      - [2, 2]\n");
  CHECK(plan_csv(plan_sweep(load_sweep_spec(block.string()), {})) ==
        plan_csv(plan_sweep(load_sweep_spec(flow.string()), {})));

  // A team's plan: each run's number of trackers after the hash, the largest team read back.
  const fs::path dir = fs::temp_directory_path() / ("obs_track_sweep_unit_" + std::to_string(::getpid()));
  const fs::path teams = dir / "teams.yaml";
  std::ofstream(teams) << "sweep_version: 1\nbase: " << test::source_path("scenarios/localization/three_trackers.yaml")
                       << "\nseeds: 1-2\naxes:\n  - trackers:\n      - - {}\n      - - {}\n        - initial: {relative_position: [40, 0]}\n";
  const SweepPlan plan = plan_sweep(load_sweep_spec(teams.string()), {});
  CHECK(plan.team_trackers == 2);
  CHECK(plan.group_trackers == std::vector<std::size_t>{1, 2});
  const std::string text = plan_csv(plan);
  CHECK(text.rfind("run,name,group,seed,scenario_hash,team_size,trackers,replicate\n", 0) == 0);
  const SweepPlan back = parse_plan_csv(text);
  CHECK(plan_csv(back) == text);
  CHECK(back.team_trackers == 2);
  CHECK(back.group_trackers == plan.group_trackers);
  CHECK(back.keys == std::vector<std::string>{"trackers"});
  // A grid point whose runs disagree on their size is no plan.
  std::string bad = text;
  const std::size_t second = bad.find('\n', bad.find('\n') + 1) + 1;  // run 1, of grid point 0 (size 1)
  std::size_t at = second;
  for (int comma = 0; comma < 5; ++comma) at = bad.find(',', at) + 1;  // its team_size
  REQUIRE(bad.substr(at, 2) == "1,");
  bad[at] = '2';
  CHECK_THROWS_WITH(parse_plan_csv(bad), Catch::Contains("plan.csv:3: team_size: a grid point's runs differ"));
}

TEST_CASE("shards partition the runs", "[sweep]") {
  CHECK(!parse_shard("0/3"));
  CHECK(!parse_shard("4/3"));
  CHECK(!parse_shard("1/0"));
  CHECK(!parse_shard("2"));
  CHECK(!parse_shard("1/3x"));
  CHECK(!parse_shard("/3"));
  const Shard s = *parse_shard("2/3");
  CHECK(s.index == 2);
  CHECK(s.count == 3);
  for (std::size_t i = 0; i < 10; ++i) {
    PlannedRun r;
    r.index = i;
    int owners = 0;
    for (std::size_t k = 1; k <= 3; ++k) owners += Shard{k, 3}.contains(r);
    CHECK(owners == 1);
  }
}

TEST_CASE("statistics: Student t quantiles and the interval of the mean", "[sweep]") {
  CHECK(student_t_975(1) == Approx(12.7062047).epsilon(1e-8));
  CHECK(student_t_975(30) == Approx(2.0422724563).epsilon(1e-9));
  CHECK(student_t_975(40) == Approx(2.0210753903).epsilon(1e-6));
  CHECK(student_t_975(100) == Approx(1.9839715185).epsilon(1e-6));
  CHECK(student_t_975(1000000) == Approx(1.9599664).epsilon(1e-7));
  const MetricSummary s = summarize({1.0, 2.0, 3.0, 4.0});
  CHECK(s.mean == 2.5);
  CHECK(s.std == Approx(1.2909944487));
  CHECK(s.ci95_hi - s.mean == Approx(3.182446305 * 1.2909944487 / 2.0));
  CHECK(s.min == 1.0);
  CHECK(s.max == 4.0);
  CHECK(summarize({7.0}).std == 0.0);
}

TEST_CASE("CSV lines split as they are written", "[sweep]") {
  CHECK(split_csv_line("a,\"b,c\",,\"d\"\"e\"") == std::vector<std::string>{"a", "b,c", "", "d\"e"});
  CHECK(text_lines("x\ny\n").size() == 2);
}
