#include "team_table.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/spill_file.hpp"
#include "obs_track/io/team_writer.hpp"
#include "obs_track/report/column_stats.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/team_record.hpp"
#include "obs_track/sweep/team_outcome.hpp"
#include "progress_line.hpp"
#include "run_records.hpp"

namespace obs_track::cli {

namespace {

// As the single trackers' table: a block of seeds at a time, so that memory does not grow with
// --seeds; each run's record waits on disk for the statistics' two passes.
constexpr std::size_t kSeedsPerBlock = 256;

// mean +- std of a column, as the single trackers' markdown prints a cell.
std::string cell(const ColumnStats& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g ± %.2g", s.mean, s.std);
  return buf;
}

}  // namespace

int run_team_table(const TeamTableRequest& q) {
  const std::vector<Scenario>& scenarios = *q.scenarios;
  const std::vector<std::uint64_t>& seeds = *q.seeds;
  std::size_t trackers = 0;
  for (const Scenario& s : scenarios) trackers = std::max(trackers, s.trackers.size());
  const std::vector<std::string> names = io::team_result_columns(trackers);
  const RunRecordLayout layout{names.size()};
  const std::size_t count = scenarios.size(), n_seeds = seeds.size();

  std::vector<io::SpillFile> records;
  for (std::size_t i = 0; i < count; ++i) records.emplace_back(q.spill);
  std::vector<int> failed(count, 0);
  ProgressLine progress("table", count * n_seeds, 0, ::isatty(STDERR_FILENO) == 1);
  std::vector<sweep::TeamOutcome> block;
  std::string bytes;
  for (std::size_t first = 0; first < n_seeds; first += kSeedsPerBlock) {
    const std::size_t width = std::min(kSeedsPerBlock, n_seeds - first);
    block.assign(count * width, sweep::TeamOutcome{});
    parallel_for(block.size(), q.jobs, [&](std::size_t j) {
      Scenario run = scenarios[j / width];
      run.noise.seed = seeds[first + j % width];
      DiscardingTeamSink sink;
      block[j] = sweep::run_team_outcome(run, sink);
      progress.run_finished(block[j].result.has_value());
    });
    for (std::size_t i = 0; i < count; ++i) {
      bytes.clear();
      for (std::size_t k = 0; k < width; ++k) {
        const sweep::TeamOutcome& r = block[i * width + k];
        const std::uint64_t seed = seeds[first + k];
        layout.append(bytes, seed, r.result ? io::team_result_values(*r.result, trackers).data() : nullptr);
        if (!r.result) {
          ++failed[i];
          std::cerr << (*q.paths)[i] << ": seed " << seed << " failed: " << r.error << '\n';
        }
      }
      records[i].write(bytes);
    }
  }
  progress.finish();

  std::string csv = "scenario,seeds";
  for (const std::string& n : names)
    for (const char* stat : {"mean", "std", "min", "max"}) csv += "," + n + "_" + stat;
  csv += ",runs_failed\n";
  RunsCsv runs(q.runs_csv, names);
  // The markdown: the team's own columns (not each tracker's), a column per team.
  const std::size_t team_columns = io::team_metric_columns().size();
  std::vector<std::vector<ColumnStats>> team_stats(count);
  int failed_total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string scenario_field = io::csv_field((*q.paths)[i]);
    const ColumnStatsTwoPass stats = record_statistics(records[i], layout, runs, scenario_field);
    failed_total += failed[i];
    csv += scenario_field + "," + q.seeds_text;
    for (std::size_t c = 0; c < layout.columns; ++c) {
      const ColumnStats st = stats.stats(c);
      if (c < team_columns) team_stats[i].push_back(st);
      for (double v : {st.mean, st.std, st.min, st.max}) {
        csv += ',';
        io::append_number(csv, v);
      }
    }
    csv += "," + std::to_string(failed[i]) + "\n";
  }
  runs.finish();
  std::string markdown = "| team (mean ± std over seeds " + q.seeds_text + ") |";
  for (const Scenario& s : scenarios) markdown += " " + s.name + " |";
  markdown += "\n|---|";
  for (std::size_t i = 0; i < count; ++i) markdown += "---|";
  markdown += "\n";
  for (std::size_t c = 0; c < team_columns; ++c) {
    markdown += "| " + names[c] + " |";
    for (std::size_t i = 0; i < count; ++i) markdown += " " + cell(team_stats[i][c]) + " |";
    markdown += "\n";
  }
  markdown += "| runs failed |";
  for (std::size_t i = 0; i < count; ++i) markdown += " " + std::to_string(failed[i]) + " |";
  markdown += "\n";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (!q.markdown.empty()) files.emplace_back(q.markdown, markdown);
  files.emplace_back(q.out_csv, csv);
  io::write_files_atomic(files, [&] {
    std::error_code ignored;
    if (runs.wanted() && std::filesystem::is_regular_file(std::filesystem::symlink_status(q.out_csv, ignored)))
      std::filesystem::remove(q.out_csv, ignored);
    runs.commit();
  });
  std::cout << markdown;
  return failed_total == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace obs_track::cli
