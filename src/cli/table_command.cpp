// obs_track table SCENARIO... [--seeds A-B] -o FILE.csv
// Runs every scenario over the seeds on all cores, writes one row of statistics per scenario
// (docs/model/settings.md, "Output files"), prints the paper's table layout, and, when the four cases of a table are
// given, the per-seed pass rates of the paper's claims.

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <set>

#include "command_work_limit.hpp"
#include "commands.hpp"
#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/lock_file.hpp"
#include "obs_track/io/output_directory.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/column_stats.hpp"
#include "obs_track/report/comparison_pairs.hpp"
#include "obs_track/report/markdown_table.hpp"
#include "obs_track/report/paper_claims.hpp"
#include "obs_track/report/paper_values.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sweep/sweep_spec.hpp"
#include "progress_line.hpp"
#include "seed_range.hpp"

namespace obs_track::cli {

namespace {

struct TableOptions {
  std::vector<std::string> scenarios;
  std::string seeds = "1";
  std::string out_csv;
  std::string markdown;
  std::string claims_csv;
  std::string runs_csv;
  std::string paper;
  std::vector<std::string> overrides;
  int jobs = 0;
  bool force = false;
};

// Index of each case of Table I among the scenarios, or -1 if the set is not the four cases.
struct CaseIndex {
  int sn = -1, on = -1, sc = -1, oc = -1;
  bool complete() const { return sn >= 0 && on >= 0 && sc >= 0 && oc >= 0; }
};

CaseIndex find_cases(const std::vector<Scenario>& scenarios) {
  CaseIndex idx;
  for (int i = 0; i < static_cast<int>(scenarios.size()); ++i) {
    const Scenario& s = scenarios[static_cast<std::size_t>(i)];
    const bool state = s.feedback == FeedbackKind::state, cbf = s.filter == FilterKind::cbf;
    int& slot = state ? (cbf ? idx.sc : idx.sn) : (cbf ? idx.oc : idx.on);
    if (slot >= 0) return {};  // two scenarios for one case: no claims
    slot = i;
  }
  return idx;
}

// Per-seed evaluation of a list of claims. cases_at(k) gives seed k's cases, or nothing when
// one of its runs failed. Fills the per-seed CSV and returns the pass-rate lines.
// With a `label`, the CSV gets a leading "vehicle" column holding it, and its header is written
// only when the CSV is still empty (several comparisons share one file).
template <class ClaimT, class CasesAt>
std::string evaluate_claims(const std::vector<ClaimT>& claims, const std::vector<std::uint64_t>& seeds,
                            CasesAt&& cases_at, std::string& per_seed_csv, const std::string& label = "") {
  std::vector<int> passed(claims.size(), 0);
  int evaluated = 0;
  if (label.empty() || per_seed_csv.empty()) {
    per_seed_csv += label.empty() ? "seed" : "vehicle,seed";
    for (const ClaimT& c : claims) per_seed_csv += std::string(",") + c.id;
    per_seed_csv += "\n";
  }
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const auto cases = cases_at(k);
    if (!cases) continue;
    ++evaluated;
    if (!label.empty()) per_seed_csv += label + ",";
    per_seed_csv += std::to_string(seeds[k]);
    for (std::size_t c = 0; c < claims.size(); ++c) {
      const bool ok = claims[c].holds(*cases);
      passed[c] += ok;
      per_seed_csv += ok ? ",1" : ",0";
    }
    per_seed_csv += "\n";
  }
  std::string out = "\nClaims (docs/model/claims.md), per seed, over " + std::to_string(evaluated) + " seeds:\n";
  for (std::size_t c = 0; c < claims.size(); ++c) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %-6s %3d/%d (%5.1f%%)  %s\n", claims[c].id, passed[c], evaluated,
                  evaluated ? 100.0 * passed[c] / evaluated : 0.0, claims[c].statement);
    out += buf;
  }
  return out;
}

// T3: the CBF's cost over the MPC's, per run (whole run) and per controller call, as means
// over the seeds where both ran. Under `table` the runs share the cores, so `bench` gives the
// figures to quote; the ratio is what the paper reports.
std::string time_ratio_line(VehicleKind vehicle, const std::vector<std::pair<const RunMetrics*, const RunMetrics*>>& runs) {
  double mpc_run = 0, cbf_run = 0, mpc_ctrl = 0, cbf_ctrl = 0;
  for (const auto& [mpc, cbf] : runs) {
    mpc_run += mpc->wall_time_s;
    cbf_run += cbf->wall_time_s;
    mpc_ctrl += mpc->controller_time_s;
    cbf_ctrl += cbf->controller_time_s;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, runs.size()));
  const std::string paper = paper_run_time_text(vehicle);
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "  T3 %s, CBF / MPC: run time %.4f (%.4f s / %.4f s per run), controller time %.4f "
                "(%.4f s / %.4f s per run); paper (run time): %s\n",
                to_string(vehicle), mpc_run > 0 ? cbf_run / mpc_run : 0.0, cbf_run / n, mpc_run / n,
                mpc_ctrl > 0 ? cbf_ctrl / mpc_ctrl : 0.0, cbf_ctrl / n, mpc_ctrl / n, paper.c_str());
  return buf;
}

// Whether claims_report has claims for this set of scenarios (decided before any run, so that a
// --claims the set cannot satisfy is refused before hours of work rather than after).
bool has_claims(const std::vector<Scenario>& scenarios) {
  if (!find_comparison_pairs(scenarios).empty()) return true;
  for (const Scenario& s : scenarios)
    if (s.vehicle != scenarios.front().vehicle) return false;
  return find_cases(scenarios).complete();
}

std::string claims_report(const std::vector<Scenario>& scenarios, const std::vector<std::uint64_t>& seeds,
                          const std::vector<BatchOutcome>& outcomes, std::string& per_seed_csv) {
  auto at = [&](int i, std::size_t k) -> const std::optional<RunMetrics>& {
    return outcomes[static_cast<std::size_t>(i) * seeds.size() + k].metrics;
  };

  if (const std::vector<ComparisonPair> pairs = find_comparison_pairs(scenarios); !pairs.empty()) {
    std::string out;
    for (const ComparisonPair& p : pairs) {
      const char* vehicle = to_string(p.vehicle);
      std::vector<std::pair<const RunMetrics*, const RunMetrics*>> timed;
      auto cases_at = [&](std::size_t k) -> std::optional<ComparisonCases> {
        if (!at(p.optimize, k) || !at(p.cbf, k)) return std::nullopt;
        timed.emplace_back(&*at(p.optimize, k), &*at(p.cbf, k));
        return ComparisonCases{*at(p.optimize, k), *at(p.cbf, k)};
      };
      const char* table = comparison_table(p.vehicle);
      out += "\n" + std::string(vehicle) + (table ? std::string(" (") + table + ")" : std::string()) + ":";
      out += evaluate_claims(comparison_claims(), seeds, cases_at, per_seed_csv, vehicle);
      out += time_ratio_line(p.vehicle, timed);
    }
    return out;
  }

  const VehicleKind vehicle = scenarios.front().vehicle;
  for (const Scenario& s : scenarios)
    if (s.vehicle != vehicle) return "";  // a mixed table has no claims
  if (const CaseIndex idx = find_cases(scenarios); idx.complete()) {
    auto cases_at = [&](std::size_t k) -> std::optional<TableCases> {
      if (!at(idx.sn, k) || !at(idx.on, k) || !at(idx.sc, k) || !at(idx.oc, k)) return std::nullopt;
      return TableCases{*at(idx.sn, k), *at(idx.on, k), *at(idx.sc, k), *at(idx.oc, k)};
    };
    return evaluate_claims(table_claims(vehicle), seeds, cases_at, per_seed_csv);
  }
  return "";
}

int run(const TableOptions& o) {
  const auto seeds = parse_seed_range(o.seeds);
  if (!seeds) {
    std::cerr << "obs_track table: --seeds " << o.seeds << ": expected N or A-B with 0 <= A <= B <= "
              << "18446744073709551615 (2^64 - 1), at most " << sweep::kMaxSeeds << " seeds\n";
    return kExitBadInput;
  }
  if (!jobs_ok("table", o.jobs)) return kExitBadInput;
  std::vector<Scenario> scenarios;
  std::vector<std::string> errors;
  for (const std::string& path : o.scenarios) {
    try {
      scenarios.push_back(io::load_scenario(path, o.overrides, limit_policy(o.force)));
    } catch (const io::ScenarioError& e) {
      errors.insert(errors.end(), e.errors().begin(), e.errors().end());
    }
  }
  std::map<std::string, std::map<std::string, double>> paper;
  if (!o.paper.empty()) {
    try {
      paper = read_paper_values(o.paper);
    } catch (const std::exception& e) {
      errors.push_back(e.what());
    }
  }
  if (!errors.empty()) {
    for (const auto& e : errors) std::cerr << e << '\n';
    return kExitBadInput;
  }
  if (!within_work_limit("table", scenarios, static_cast<double>(seeds->size()), o.force)) return kExitBadInput;
  if (!o.claims_csv.empty() && !has_claims(scenarios)) {
    std::cerr << "obs_track table: --claims needs the four cases (state/output x none/cbf) of one vehicle, "
                 "or per vehicle the observability MPC and a CBF case, all under output feedback\n";
    return kExitBadInput;
  }
  // Where the results go is checked before the runs, not after them; each output directory is
  // locked so that two commands cannot mix their files there.
  std::vector<std::string> outputs;
  for (const std::string& file : {o.out_csv, o.markdown, o.claims_csv, o.runs_csv})
    if (!file.empty()) outputs.push_back(file);
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ignored;
      if (std::filesystem::weakly_canonical(outputs[i], ignored) == std::filesystem::weakly_canonical(outputs[j], ignored)) {
        std::cerr << "obs_track table: " << outputs[i] << " is given for two outputs (-o, --markdown, --claims, --runs): "
                  << "expected a file for each\n";
        return kExitBadInput;
      }
    }
  // An output never replaces an input: `-o s.yaml` beside `s.yaml` would overwrite the scenario.
  try {
    std::vector<std::filesystem::path> inputs(o.scenarios.begin(), o.scenarios.end());
    if (!o.paper.empty()) inputs.push_back(o.paper);
    io::refuse_output_onto_input(std::vector<std::filesystem::path>(outputs.begin(), outputs.end()), inputs);
  } catch (const std::exception& e) {
    std::cerr << "obs_track table: " << e.what() << '\n';
    return kExitBadInput;
  }
  std::vector<io::LockFile> locks;
  try {
    std::set<std::filesystem::path> directories;
    for (const std::string& file : outputs) {
      io::check_output_file_directory(file);
      const std::filesystem::path parent = std::filesystem::path(file).parent_path();
      std::error_code ignored;
      directories.insert(std::filesystem::weakly_canonical(parent.empty() ? "." : parent, ignored));
    }
    for (const std::filesystem::path& d : directories) locks.push_back(io::lock_output_directory(d));
  } catch (const std::exception& e) {
    std::cerr << "obs_track table: " << e.what() << '\n';
    return kExitFailure;
  }

  std::vector<Scenario> runs;
  for (const Scenario& s : scenarios) {
    for (std::uint64_t seed : *seeds) {
      runs.push_back(s);
      runs.back().noise.seed = seed;
    }
  }
  // Progress on stderr as the sweep's (progress_line.hpp): on a terminal one line rewritten in
  // place, otherwise (a log, a cluster job) a line every 5 s and one at the end.
  std::vector<BatchOutcome> outcomes(runs.size());
  ProgressLine progress("table", runs.size(), 0, ::isatty(STDERR_FILENO) == 1);
  parallel_for(runs.size(), o.jobs, [&](std::size_t i) {
    outcomes[i] = std::move(run_batch({runs[i]}, 1).front());  // one run, on this worker's thread
    progress.run_finished(outcomes[i].metrics.has_value());
  });
  progress.finish();

  std::string csv = "scenario,seeds";
  for (const MetricColumn& c : metric_columns())
    for (const char* stat : {"mean", "std", "min", "max"}) csv += std::string(",") + c.name + "_" + stat;
  csv += ",runs_failed\n";
  // --runs: one row per run (scenario, seed, every metric; the metrics empty when it failed),
  // for paired comparisons of two sets over the same seeds (scripts/guards.py).
  std::string runs_csv = "scenario,seed";
  for (const MetricColumn& c : metric_columns()) runs_csv += std::string(",") + c.name;
  runs_csv += "\n";
  std::vector<TableColumn> columns;
  int failed_total = 0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    TableColumn col;
    col.title = scenarios[i].name;
    col.filter = to_string(scenarios[i].filter);
    col.feedback = to_string(scenarios[i].feedback);
    col.controller = to_string(scenarios[i].nominal);
    if (auto p = paper.find(scenarios[i].name); p != paper.end()) col.paper = p->second;
    std::vector<const RunMetrics*> ok;
    for (std::size_t k = 0; k < seeds->size(); ++k) {
      const BatchOutcome& r = outcomes[i * seeds->size() + k];
      runs_csv += io::csv_field(o.scenarios[i]) + "," + std::to_string((*seeds)[k]);
      for (const MetricColumn& c : metric_columns()) {
        runs_csv += ',';
        if (r.metrics) io::append_number(runs_csv, c.of(*r.metrics));
      }
      runs_csv += '\n';
      if (r.metrics) {
        ok.push_back(&*r.metrics);
        if (r.metrics->health_ok == 0.0)
          std::cerr << o.scenarios[i] << ": seed " << (*seeds)[k] << ": warning: numerical health check failed "
                    << "(see the health_* columns)\n";
      } else {
        ++col.failed;
        std::cerr << o.scenarios[i] << ": seed " << (*seeds)[k] << " failed: " << r.error << '\n';
      }
    }
    failed_total += col.failed;
    col.seeds = static_cast<int>(seeds->size());
    csv += io::csv_field(o.scenarios[i]) + "," + o.seeds;
    for (const MetricColumn& c : metric_columns()) {
      std::vector<double> values;
      for (const RunMetrics* m : ok) values.push_back(c.of(*m));
      const ColumnStats s = column_stats(values);
      col.stats[c.name] = s;
      for (double v : {s.mean, s.std, s.min, s.max}) {
        csv += ',';
        io::append_number(csv, v);
      }
    }
    csv += "," + std::to_string(col.failed) + "\n";
    columns.push_back(std::move(col));
  }

  std::string per_seed_claims;
  const std::string markdown = markdown_table(columns) + claims_report(scenarios, *seeds, outcomes, per_seed_claims);
  try {
    // One set: the CSV, its markdown and its claims are all new or all old.
    std::vector<std::pair<std::filesystem::path, std::string>> files;
    if (!o.markdown.empty()) files.emplace_back(o.markdown, markdown);
    if (!o.claims_csv.empty()) files.emplace_back(o.claims_csv, per_seed_claims);
    if (!o.runs_csv.empty()) files.emplace_back(o.runs_csv, runs_csv);
    files.emplace_back(o.out_csv, csv);
    io::write_files_atomic(files);
  } catch (const std::exception& e) {
    std::cerr << "obs_track table: cannot write results: " << e.what() << '\n';
    return kExitFailure;
  }
  std::cout << markdown;
  return failed_total == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Action add_table_command(CLI::App& app) {
  auto o = std::make_shared<TableOptions>();
  CLI::App* cmd = app.add_subcommand("table", "Run scenarios over seeds; write per-scenario statistics and the paper's table");
  cmd->add_option("scenarios", o->scenarios, "Scenario YAML files (one table column each)")->required();
  cmd->add_option("--seeds", o->seeds, "Seeds: N or A-B (inclusive)")->capture_default_str();
  cmd->add_option("-o,--output", o->out_csv, "Output CSV (one row per scenario)")->required();
  cmd->add_option("--markdown", o->markdown, "Also write the Markdown table (and claims) to this file");
  cmd->add_option("--claims", o->claims_csv, "Write per-seed claim results (needs the four cases) to this CSV");
  cmd->add_option("--runs", o->runs_csv, "Also write one row per run (scenario, seed, every metric) to this CSV");
  cmd->add_option("--paper", o->paper, "CSV of the paper's values to print beside ours");
  add_set_option(*cmd, o->overrides);
  add_force_option(*cmd, o->force);
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: all cores)");
  return [o] { return run(*o); };
}

}  // namespace obs_track::cli
