// obs_track table SCENARIO... [--seeds A-B] -o FILE.csv
// Runs every scenario over the seeds on all cores, writes one row of statistics per scenario
// (docs/model/settings.md, "Output files"), prints the paper's table layout, and, when the four cases of a table are
// given, the per-seed pass rates of the paper's claims.

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <iostream>
#include <set>

#include "command_work_limit.hpp"
#include "commands.hpp"
#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/lock_file.hpp"
#include "obs_track/io/output_directory.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/spill_file.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/column_stats.hpp"
#include "obs_track/report/comparison_pairs.hpp"
#include "obs_track/report/markdown_table.hpp"
#include "obs_track/report/paper_claims.hpp"
#include "obs_track/report/paper_values.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/io/sweep_file.hpp"
#include "progress_line.hpp"
#include "run_records.hpp"
#include "seed_range.hpp"
#include "team_table.hpp"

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

// One list of claims evaluated seed by seed, as the runs finish: the pass counts, and for
// --claims a line per seed, kept on disk until the end (io/spill_file.hpp). With a `label`, each
// line starts with a "vehicle" column holding it (several comparisons share one file).
template <class ClaimT>
class ClaimTally {
 public:
  ClaimTally(const std::vector<ClaimT>& claims, std::string label, const std::optional<std::filesystem::path>& spill)
      : claims_(&claims), label_(std::move(label)), passed_(claims.size(), 0) {
    if (spill) lines_.emplace(*spill);
  }

  template <class Cases>
  void add(std::uint64_t seed, const Cases& cases) {
    ++evaluated_;
    std::string line = label_.empty() ? "" : label_ + ",";
    line += std::to_string(seed);
    for (std::size_t c = 0; c < claims_->size(); ++c) {
      const bool ok = (*claims_)[c].holds(cases);
      passed_[c] += ok;
      line += ok ? ",1" : ",0";
    }
    if (lines_) lines_->write(line + "\n");
  }

  std::string header() const {
    std::string text = label_.empty() ? "seed" : "vehicle,seed";
    for (const ClaimT& c : *claims_) text += std::string(",") + c.id;
    return text + "\n";
  }

  // Copies the per-seed lines into `out`.
  void write_lines(io::AtomicFileWriter& out) {
    if (lines_) lines_->read_all([&](std::string_view piece) { out.write(piece); });
  }

  std::string report() const {
    std::string out = "\nClaims (docs/model/claims.md), per seed, over " + std::to_string(evaluated_) + " seeds:\n";
    for (std::size_t c = 0; c < claims_->size(); ++c) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "  %-6s %3d/%d (%5.1f%%)  %s\n", (*claims_)[c].id, passed_[c], evaluated_,
                    evaluated_ ? 100.0 * passed_[c] / evaluated_ : 0.0, (*claims_)[c].statement);
      out += buf;
    }
    return out;
  }

 private:
  const std::vector<ClaimT>* claims_;
  std::string label_;
  std::vector<int> passed_;
  int evaluated_ = 0;
  std::optional<io::SpillFile> lines_;
};

// T3's sums: the CBF's cost over the MPC's, per run (whole run) and per controller call, as means
// over the seeds where both ran. Under `table` the runs share the cores, so `bench` gives the
// figures to quote; the ratio is what the paper reports.
struct RunTimeSums {
  double mpc_run = 0, cbf_run = 0, mpc_ctrl = 0, cbf_ctrl = 0;
  std::size_t runs = 0;
  void add(const RunMetrics& mpc, const RunMetrics& cbf) {
    mpc_run += mpc.wall_time_s;
    cbf_run += cbf.wall_time_s;
    mpc_ctrl += mpc.controller_time_s;
    cbf_ctrl += cbf.controller_time_s;
    ++runs;
  }
};

std::string time_ratio_line(VehicleKind vehicle, const RunTimeSums& t) {
  const double n = static_cast<double>(std::max<std::size_t>(1, t.runs));
  const std::string paper = paper_run_time_text(vehicle);
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "  T3 %s, CBF / MPC: run time %.4f (%.4f s / %.4f s per run), controller time %.4f "
                "(%.4f s / %.4f s per run); paper (run time): %s\n",
                to_string(vehicle), t.mpc_run > 0 ? t.cbf_run / t.mpc_run : 0.0, t.cbf_run / n, t.mpc_run / n,
                t.mpc_ctrl > 0 ? t.cbf_ctrl / t.mpc_ctrl : 0.0, t.cbf_ctrl / n, t.mpc_ctrl / n, paper.c_str());
  return buf;
}

// Whether TableClaims has claims for this set of scenarios (decided before any run, so that a
// --claims the set cannot satisfy is refused before hours of work rather than after).
bool has_claims(const std::vector<Scenario>& scenarios) {
  if (!find_comparison_pairs(scenarios).empty()) return true;
  for (const Scenario& s : scenarios)
    if (s.vehicle != scenarios.front().vehicle) return false;
  return find_cases(scenarios).complete();
}

// The claims a set of scenarios checks: per comparison pair (the observability MPC against a
// CBF case, per vehicle), or the four cases of one vehicle, or none; fed one seed at a time.
class TableClaims {
 public:
  using MetricsOf = std::function<const std::optional<RunMetrics>&(int scenario)>;

  // `spill`: where the per-seed lines wait for the --claims file (none: not kept).
  TableClaims(const std::vector<Scenario>& scenarios, const std::optional<std::filesystem::path>& spill) {
    for (const ComparisonPair& p : find_comparison_pairs(scenarios))
      pairs_.push_back({p, ClaimTally<ComparisonClaim>(comparison_claims(), to_string(p.vehicle), spill), {}});
    if (!pairs_.empty()) return;
    for (const Scenario& s : scenarios)
      if (s.vehicle != scenarios.front().vehicle) return;  // a mixed table has no claims
    if (const CaseIndex idx = find_cases(scenarios); idx.complete()) {
      cases_ = idx;
      vehicle_ = scenarios.front().vehicle;
      table_.emplace(table_claims(vehicle_), "", spill);
    }
  }

  void add_seed(std::uint64_t seed, const MetricsOf& at) {
    for (Pair& p : pairs_) {
      const std::optional<RunMetrics>& mpc = at(p.pair.optimize);
      const std::optional<RunMetrics>& cbf = at(p.pair.cbf);
      if (!mpc || !cbf) continue;
      p.times.add(*mpc, *cbf);
      p.tally.add(seed, ComparisonCases{*mpc, *cbf});
    }
    if (table_) {
      const CaseIndex& i = *cases_;
      if (!at(i.sn) || !at(i.on) || !at(i.sc) || !at(i.oc)) return;
      table_->add(seed, TableCases{*at(i.sn), *at(i.on), *at(i.sc), *at(i.oc)});
    }
  }

  std::string report() const {
    std::string out;
    for (const Pair& p : pairs_) {
      const char* table = comparison_table(p.pair.vehicle);
      out += "\n" + std::string(to_string(p.pair.vehicle)) + (table ? std::string(" (") + table + ")" : std::string()) + ":";
      out += p.tally.report();
      out += time_ratio_line(p.pair.vehicle, p.times);
    }
    if (table_) out += table_->report();
    return out;
  }

  // The --claims file: one header, then every seed's line, comparison by comparison.
  void write_csv(io::AtomicFileWriter& out) {
    if (!pairs_.empty()) out.write(pairs_.front().tally.header());
    for (Pair& p : pairs_) p.tally.write_lines(out);
    if (table_) {
      out.write(table_->header());
      table_->write_lines(out);
    }
  }

 private:
  struct Pair {
    ComparisonPair pair;
    ClaimTally<ComparisonClaim> tally;
    RunTimeSums times;
  };
  std::vector<Pair> pairs_;
  std::optional<CaseIndex> cases_;
  VehicleKind vehicle_{};
  std::optional<ClaimTally<Claim>> table_;
};

// A block of seeds runs at once (every scenario's runs of it on all cores) and is then folded
// into the records and the claims: the most the table holds in memory, whatever --seeds says.
constexpr std::size_t kSeedsPerBlock = 256;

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
  // Teams (trackers:) have a table of their own (team_table.hpp): their summary's columns, no
  // claims and no paper's values.
  const std::size_t teams = static_cast<std::size_t>(
      std::count_if(scenarios.begin(), scenarios.end(), [](const Scenario& s) { return s.is_team(); }));
  if (teams > 0 && teams < scenarios.size()) {
    std::cerr << "obs_track table: teams (scenarios with trackers:) and single trackers in separate calls: their "
                 "columns differ\n";
    return kExitBadInput;
  }
  if (teams > 0 && (!o.claims_csv.empty() || !o.paper.empty())) {
    std::cerr << "obs_track table: " << (o.claims_csv.empty() ? "--paper" : "--claims")
              << ": a team's table has no claims and no paper's values (they are the single tracker's tables)\n";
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
  // The directories the checks created: a table that then cannot write (a full disk) removes
  // them again, its locks released first, so that the failure leaves nothing new behind.
  std::vector<io::CreatedDirectories> created;
  auto leave_nothing = [&] {
    locks.clear();
    for (const io::CreatedDirectories& c : created) io::remove_created(c);
  };
  try {
    std::set<std::filesystem::path> directories;
    for (const std::string& file : outputs) {
      created.push_back(io::check_output_file_directory(file));
      const std::filesystem::path parent = std::filesystem::path(file).parent_path();
      std::error_code ignored;
      directories.insert(std::filesystem::weakly_canonical(parent.empty() ? "." : parent, ignored));
    }
    for (const std::filesystem::path& d : directories) locks.push_back(io::lock_output_directory(d));
  } catch (const std::exception& e) {
    std::cerr << "obs_track table: " << e.what() << '\n';
    leave_nothing();
    return kExitFailure;
  }

  // The runs, a block of seeds at a time, each block folded in seed order into what the outputs
  // need: a record per run on disk (for the statistics' two passes and --runs) and the claims'
  // counts. Memory is a block's runs, whatever the number of seeds. Nothing in a block depends
  // on the blocking: each run is its scenario at its seed alone.
  const std::size_t count = scenarios.size(), n_seeds = seeds->size();
  const RunRecordLayout layout{metric_columns().size()};
  const std::filesystem::path parent = std::filesystem::path(o.out_csv).parent_path();
  const std::filesystem::path spill = parent.empty() ? std::filesystem::path(".") : parent;
  if (teams > 0) {
    TeamTableRequest request{&o.scenarios, &scenarios, &*seeds, o.seeds, o.jobs, o.out_csv, o.markdown, o.runs_csv,
                             spill};
    try {
      return run_team_table(request);
    } catch (const std::exception& e) {  // io::WriteError: a full disk, an unwritable output
      std::cerr << "obs_track table: cannot write results: " << e.what() << '\n';
      leave_nothing();
      return kExitFailure;
    }
  }
  std::vector<io::SpillFile> records;
  std::optional<TableClaims> claims;
  std::vector<int> failed(count, 0);
  // Progress on stderr as the sweep's (progress_line.hpp): on a terminal one line rewritten in
  // place, otherwise (a log, a cluster job) a line every 5 s and one at the end.
  ProgressLine progress("table", count * n_seeds, 0, ::isatty(STDERR_FILENO) == 1);
  try {
    for (std::size_t i = 0; i < count; ++i) records.emplace_back(spill);
    claims.emplace(scenarios, o.claims_csv.empty() ? std::nullopt : std::optional<std::filesystem::path>(spill));
    std::vector<BatchOutcome> block;
    std::string bytes;
    std::vector<double> values(layout.columns);
    for (std::size_t first = 0; first < n_seeds; first += kSeedsPerBlock) {
      const std::size_t width = std::min(kSeedsPerBlock, n_seeds - first);
      block.assign(count * width, BatchOutcome{});
      parallel_for(block.size(), o.jobs, [&](std::size_t j) {
        Scenario run = scenarios[j / width];
        run.noise.seed = (*seeds)[first + j % width];
        block[j] = std::move(run_batch({run}, 1).front());  // one run, on this worker's thread
        progress.run_finished(block[j].metrics.has_value());
      });
      for (std::size_t i = 0; i < count; ++i) {
        bytes.clear();
        for (std::size_t k = 0; k < width; ++k) {
          const BatchOutcome& r = block[i * width + k];
          const std::uint64_t seed = (*seeds)[first + k];
          if (r.metrics)
            for (std::size_t c = 0; c < layout.columns; ++c) values[c] = metric_columns()[c].of(*r.metrics);
          layout.append(bytes, seed, r.metrics ? values.data() : nullptr);
          if (!r.metrics) {
            ++failed[i];
            std::cerr << o.scenarios[i] << ": seed " << seed << " failed: " << r.error << '\n';
          } else if (r.metrics->health_ok == 0.0) {
            std::cerr << o.scenarios[i] << ": seed " << seed << ": warning: numerical health check failed "
                      << "(see the health_* columns)\n";
          }
        }
        records[i].write(bytes);
      }
      for (std::size_t k = 0; k < width; ++k)
        claims->add_seed((*seeds)[first + k], [&](int i) -> const std::optional<RunMetrics>& {
          return block[static_cast<std::size_t>(i) * width + k].metrics;
        });
    }
  } catch (const io::WriteError& e) {
    progress.finish();
    std::cerr << "obs_track table: cannot write results: " << e.what() << '\n';
    leave_nothing();
    return kExitFailure;
  }
  progress.finish();

  std::string csv = "scenario,seeds";
  for (const MetricColumn& c : metric_columns())
    for (const char* stat : {"mean", "std", "min", "max"}) csv += std::string(",") + c.name + "_" + stat;
  csv += ",runs_failed\n";
  std::vector<TableColumn> columns;
  int failed_total = 0;
  std::string markdown;
  try {
    // --runs: one row per run (scenario, seed, every metric; the metrics empty when it failed),
    // for paired comparisons of two sets over the same seeds (scripts/guards.py); streamed from
    // the records, as is --claims, and published with the other outputs as one set.
    std::optional<io::AtomicFileWriter> claims_file;
    std::vector<std::string> names;
    for (const MetricColumn& c : metric_columns()) names.emplace_back(c.name);
    RunsCsv runs(o.runs_csv, names);
    for (std::size_t i = 0; i < count; ++i) {
      TableColumn col;
      col.title = scenarios[i].name;
      col.filter = to_string(scenarios[i].filter);
      col.feedback = to_string(scenarios[i].feedback);
      col.controller = to_string(scenarios[i].nominal);
      if (auto p = paper.find(scenarios[i].name); p != paper.end()) col.paper = p->second;
      col.failed = failed[i];
      col.seeds = static_cast<int>(n_seeds);
      const ColumnStatsTwoPass stats = record_statistics(records[i], layout, runs, io::csv_field(o.scenarios[i]));
      failed_total += col.failed;
      csv += io::csv_field(o.scenarios[i]) + "," + o.seeds;
      for (std::size_t c = 0; c < layout.columns; ++c) {
        const ColumnStats st = stats.stats(c);
        col.stats[metric_columns()[c].name] = st;
        for (double v : {st.mean, st.std, st.min, st.max}) {
          csv += ',';
          io::append_number(csv, v);
        }
      }
      csv += "," + std::to_string(col.failed) + "\n";
      columns.push_back(std::move(col));
    }
    runs.finish();
    if (!o.claims_csv.empty()) {
      claims_file.emplace(o.claims_csv);
      claims->write_csv(*claims_file);
      claims_file->finish();
    }
    markdown = markdown_table(columns) + claims->report();
    // One set: the CSV, its markdown, its claims and its runs are all new or all old.
    std::vector<std::pair<std::filesystem::path, std::string>> files;
    if (!o.markdown.empty()) files.emplace_back(o.markdown, markdown);
    files.emplace_back(o.out_csv, csv);
    io::write_files_atomic(files, [&] {
      // The table is the set's mark: an old one goes before a streamed member is renamed (as
      // write_files_atomic does for the set it holds), so a kill in between never leaves it
      // beside new runs.
      std::error_code ignored;
      if ((claims_file || runs.wanted()) && std::filesystem::is_regular_file(std::filesystem::symlink_status(o.out_csv, ignored)))
        std::filesystem::remove(o.out_csv, ignored);
      if (claims_file) claims_file->commit();
      runs.commit();
    });
  } catch (const std::exception& e) {
    std::cerr << "obs_track table: cannot write results: " << e.what() << '\n';
    leave_nothing();
    return kExitFailure;
  }
  std::cout << markdown;
  return failed_total == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Action add_table_command(CLI::App& app) {
  auto o = std::make_shared<TableOptions>();
  CLI::App* cmd = app.add_subcommand(
      "table", "Run scenarios over seeds; write per-scenario statistics and the paper's table (teams: their summary's)");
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
