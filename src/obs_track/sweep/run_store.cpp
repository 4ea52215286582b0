#include "obs_track/sweep/run_store.hpp"

#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <variant>

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/math/text_excerpt.hpp"
#include "obs_track/io/spill_file.hpp"
#include "obs_track/io/input_file.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sweep/aggregate.hpp"
#include "obs_track/sweep/csv_line.hpp"
#include "obs_track/sweep/runs_table.hpp"

namespace obs_track::sweep {
namespace {

namespace fs = std::filesystem;

constexpr const char* kResult = "result.csv";
// result.csv's last line: the hash of the scenario the run simulated (run_plan.hpp). A result
// counts only for the run of the plan with that hash, so a result left by another sweep, by
// an edited or deleted plan.csv, or by a hand-edited result.csv cannot pass as this sweep's.
constexpr std::string_view kHashField = "scenario_hash,";

std::string hash_line(const PlannedRun& run) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(run.scenario_hash));
  return std::string(kHashField) + buffer + "\n";
}

// The sweep directory's own files are read back as untrusted input, through the scenarios' reader
// (io/input_file.hpp): a regular file only, checked on the open descriptor (a FIFO put in a
// run's place never blocks), and at most `max_bytes` (a result of a few kB; a plan of 1e7 runs).
// nullopt when there is no such file; a file that is there but cannot be read is an error.
constexpr std::size_t kMaxResultBytes = std::size_t{1} << 20;
constexpr std::size_t kMaxPlanBytes = std::size_t{2} << 30;

std::optional<std::string> read_file(const fs::path& path, std::size_t max_bytes = kMaxResultBytes) {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) return std::nullopt;
  std::variant<std::string, io::InputFileProblem> read = io::read_input_file(path.string(), max_bytes);
  if (const auto* problem = std::get_if<io::InputFileProblem>(&read))
    throw std::runtime_error(path.string() + ": cannot read file (" + problem->reason + ")");
  return std::get<std::string>(std::move(read));
}

// A temporary of io::write_file_atomic: ".NAME.<16 hex>.tmp".
bool is_temporary(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 5 && name.front() == '.' && name.ends_with(".tmp");
}

}  // namespace

fs::path run_directory(const fs::path& dir, const PlannedRun& run) { return dir / run.name; }

namespace {

// Opens DIR's own file for reading in pieces, as read_file does whole: nullopt when it is not there.
bool open_own_file(io::InputFileReader& reader, const fs::path& path, std::size_t max_bytes) {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) return false;
  if (const std::optional<io::InputFileProblem> problem = reader.open(path.string(), max_bytes))
    throw std::runtime_error(path.string() + ": cannot read file (" + problem->reason + ")");
  return true;
}

// Hands each line of `file` (its pieces read a megabyte at a time; a line may span two) to
// `line` while it returns true.
void each_line(io::InputFileReader& file, const fs::path& path, const std::function<bool(std::string_view)>& line) {
  std::string pending, block(std::size_t{1} << 20, '\0');
  std::optional<io::InputFileProblem> problem;
  for (;;) {
    const std::size_t got = file.read(block.data(), block.size(), problem);
    if (problem) throw std::runtime_error(path.string() + ": cannot read file (" + problem->reason + ")");
    if (got == 0) break;
    pending.append(block.data(), got);
    std::size_t start = 0;
    for (std::size_t end; (end = pending.find('\n', start)) != std::string::npos; start = end + 1)
      if (!line(std::string_view(pending).substr(start, end - start))) return;
    pending.erase(0, start);
  }
  if (!pending.empty()) line(pending);
}

}  // namespace

bool check_plan(const fs::path& dir, const SweepPlan& plan) {
  const fs::path path = dir / "plan.csv";
  io::InputFileReader file;
  if (!open_own_file(file, path, kMaxPlanBytes)) return false;
  // The plan as it would be written, piece by piece, against the file's bytes: neither is held whole.
  bool same = true;
  std::string read;
  std::optional<io::InputFileProblem> problem;
  write_plan_csv(plan, [&](std::string_view piece) {
    if (!same || problem) return;
    read.resize(piece.size());
    const std::size_t got = file.read(read.data(), piece.size(), problem);
    same = !problem && got == piece.size() && std::string_view(read.data(), got) == piece;
  });
  if (problem) throw std::runtime_error(path.string() + ": cannot read file (" + problem->reason + ")");
  char extra = 0;
  if (same && file.read(&extra, 1, problem) != 0) same = false;  // the file goes on past the plan
  if (problem) throw std::runtime_error(path.string() + ": cannot read file (" + problem->reason + ")");
  if (same) return true;
  throw PlanMismatch(dir.string() + ": holds the runs of a different sweep (its plan.csv differs: other axes, "
                                    "values, seeds, scenario settings or the sweep's timeseries setting); use another output "
                                    "directory");
}

void prepare_plan(const fs::path& dir, const SweepPlan& plan) {
  if (check_plan(dir, plan)) return;
  io::AtomicFileWriter file(dir / "plan.csv");
  write_plan_csv(plan, [&](std::string_view piece) { file.write(piece); });
  file.commit();
}

ResultCheck check_result(const std::string& text, const SweepPlan& plan, const PlannedRun& run) {
  const std::string header = runs_csv_header(plan);
  const std::string hash = hash_line(run);
  ResultCheck check;
  if (!text.starts_with(header) || !text.ends_with(hash) || text.size() <= header.size() + hash.size()) {
    check.problem = "not a result of this run (its header or scenario hash differs from the plan's)";
    return check;
  }
  const std::string_view row = std::string_view(text).substr(header.size(), text.size() - header.size() - hash.size());
  if (row.back() != '\n' || row.find('\n') != row.size() - 1) {
    check.problem = "not a result of this run (expected one row)";
    return check;
  }
  // Its numbers read back as any input's: a row that does not parse, or an 'ok' row with a
  // non-finite metric, is no result (the run is done again), and the problem names its line (2)
  // and field.
  try {
    parse_runs_row(plan, row.substr(0, row.size() - 1));
  } catch (const std::exception& e) {
    check.problem = std::string("line 2: ") + e.what();
    return check;
  }
  check.row = std::string(row);
  return check;
}

void check_sharding(const fs::path& dir, const Shard& shard, bool record) {
  const fs::path path = dir / "sharding.txt";
  const std::string mine = "shards: " + std::to_string(shard.count) + "\n";
  const std::optional<std::string> text = read_file(path);
  if (!text) {
    if (record) io::write_file_atomic(path, mine);
    return;
  }
  if (*text == mine) return;
  const std::string recorded = quoted_excerpt(text->substr(0, text->find('\n')));
  throw PlanMismatch(dir.string() + ": its runs are split into shards as " + recorded + " (" + path.string() +
                     "); --shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                     " would split them another way (runs done twice, or by two processes at once): use the same "
                     "number of shards, or another output directory");
}

std::optional<std::string> result_problem(const fs::path& dir, const SweepPlan& plan, const PlannedRun& run) {
  const fs::path path = run_directory(dir, run) / kResult;
  const std::optional<std::string> text = read_file(path);
  if (!text) return std::nullopt;
  const ResultCheck check = check_result(*text, plan, run);
  if (check.row) return std::nullopt;
  return path.string() + ": " + check.problem;
}

bool run_finished(const fs::path& dir, const SweepPlan& plan, const PlannedRun& run) {
  const std::optional<std::string> text = read_file(run_directory(dir, run) / kResult);
  return text && check_result(*text, plan, run).row.has_value();
}

bool clear_unfinished(const fs::path& dir, const PlannedRun& run) {
  // Only a real directory is ours to clear: a link in a run's place (to a directory elsewhere)
  // would be removed, or written through; a file or a FIFO there is not ours either.
  std::error_code ignored;
  const fs::path path = run_directory(dir, run);
  const fs::file_status status = fs::symlink_status(path, ignored);
  if (fs::exists(status) && !fs::is_directory(status)) return false;
  fs::remove_all(path, ignored);
  return true;
}

void remove_temporaries(const fs::path& dir) {
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error))
    if (e.is_regular_file() && is_temporary(e.path())) fs::remove(e.path(), error);
}

namespace {

// A run's directory as every run leaves it: its resolved scenario, its summary (a finished run's),
// and last its result.csv (the runs.csv row and the scenario hash), from which on the run counts as
// finished. `commit` publishes the run's streamed files first.
void store_files(const fs::path& dir, const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                 const std::optional<std::string>& summary, const std::function<void()>& commit,
                 const std::string& row) {
  const fs::path out = run_directory(dir, run);
  fs::create_directories(out);
  io::write_file_atomic(out / "scenario.yaml", io::scenario_to_yaml(scenario));
  if (summary) {
    commit();
    io::write_file_atomic(out / "summary.csv", *summary);
  }
  io::write_file_atomic(out / kResult, runs_csv_header(plan) + row + hash_line(run));
}

}  // namespace

void store_run(const fs::path& dir, const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
               io::TimeseriesWriter* timeseries, const BatchOutcome& outcome) {
  std::optional<std::string> summary;
  if (outcome.metrics) {
    const io::SummaryRow row{run.name + "/scenario.yaml", outcome.labels, scenario.noise.seed, *outcome.metrics};
    summary = io::summary_csv_header() + io::summary_csv_line(row);
  }
  store_files(dir, plan, run, scenario, summary, [&] {
    if (timeseries) timeseries->commit();
  }, runs_csv_row(plan, run, scenario, outcome));
}

void store_team_run(const fs::path& dir, const SweepPlan& plan, const PlannedRun& run, const Scenario& scenario,
                    io::TeamFilesWriter* files, const TeamOutcome& outcome) {
  std::optional<std::string> summary;
  if (outcome.result)
    summary = io::team_summary_header(*outcome.result) +
              io::team_summary_line(run.name + "/scenario.yaml", scenario.noise.seed, *outcome.result);
  store_files(dir, plan, run, scenario, summary, [&] {
    if (!files) return;
    files->finish();
    files->commit();
  }, runs_csv_row(plan, run, scenario, outcome));
}

CollectCounts collect_tables(const fs::path& dir) {
  // plan.csv a line at a time, each run's result read as its line comes, runs.csv and
  // aggregate.csv streamed into their temporaries and a grid point's statistics made when its
  // last run is read (AggregateCsvWriter): memory does not grow with the number of runs.
  const fs::path plan_path = dir / "plan.csv";
  io::InputFileReader file;
  if (!open_own_file(file, plan_path, kMaxPlanBytes))
    throw std::runtime_error(dir.string() + ": no plan.csv (not a sweep output directory)");
  SweepPlan plan;
  PlanCsvReader reader;
  io::AtomicFileWriter runs_file(dir / "runs.csv"), aggregate_file(dir / "aggregate.csv");
  AggregateCsvWriter aggregate(dir);
  std::string runs, aggregated;
  CollectCounts counts;
  std::size_t line_number = 0;
  std::optional<std::size_t> group;  // the grid point being read
  // Hands a buffer to its file once it holds a megabyte (or at the end).
  auto flush = [](std::string& buffer, io::AtomicFileWriter& file, bool always) {
    if (!always && buffer.size() < (std::size_t{1} << 20)) return;
    file.write(buffer);
    buffer.clear();
  };
  auto line = [&](std::string_view text) {
    ++line_number;
    try {
      if (line_number == 1) {
        reader.header(text, plan);
        runs = runs_csv_header(plan);
        aggregated = aggregate.header(plan);
        return;
      }
      const PlannedRun run = reader.run(text, line_number, plan);
      if (group && *group != run.group) aggregated += aggregate.end_group(plan, *group);
      group = run.group;
      const fs::path path = run_directory(dir, run) / kResult;
      const std::optional<std::string> result = read_file(path);
      std::optional<ResultCheck> check;
      if (result) check = check_result(*result, plan, run);
      if (!result || !check->row) {
        // No result, or a stale one (another plan's) or one that does not read back: no result of
        // this sweep, missing, to be run again.
        runs += missing_row(plan, run);
        aggregate.add({"missing", {}});
        ++counts.missing;
        if (result) {
          ++counts.stale;
          counts.refused.push_back(path.string() + ": " + check->problem);
        }
      } else {
        const std::string_view row = *check->row;
        const RunRow parsed = parse_runs_row(plan, row.substr(0, row.size() - 1));  // checked above
        (parsed.status == "ok" ? counts.ok : counts.failed) += 1;
        aggregate.add(parsed);
        runs += row;
      }
      flush(runs, runs_file, false);
      flush(aggregated, aggregate_file, false);
    } catch (const io::WriteError&) {
      throw;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      // A plan line's problem is located at the directory's file ("DIR/plan.csv:3: ..."), as every
      // other reader's refusal; a result's names its own file already.
      if (what.rfind("plan.csv", 0) == 0) throw std::runtime_error(dir.string() + "/" + what);
      throw;
    }
  };
  // A team's plan: its largest team first (runs.csv's header has its columns), from a reading of
  // its own. A line that does not read ends that reading; the reading below refuses it.
  {
    io::InputFileReader first;
    SweepPlan sizes;
    PlanCsvReader sizes_reader;
    std::size_t number = 0;
    if (open_own_file(first, plan_path, kMaxPlanBytes)) {
      try {
        each_line(first, plan_path, [&](std::string_view text) {
          if (++number == 1) {
            sizes_reader.header(text, sizes);
            return sizes_reader.team();  // one tracker's plan: nothing more to learn
          }
          sizes_reader.run(text, number, sizes);
          return true;
        });
      } catch (const io::WriteError&) {
        throw;
      } catch (const std::runtime_error&) {
      }
    }
    plan.team_trackers = sizes.team_trackers;
  }
  each_line(file, plan_path, [&](std::string_view text) {
    line(text);
    return true;
  });
  if (line_number == 0) throw std::runtime_error(plan_path.string() + " is empty");
  if (group) aggregated += aggregate.end_group(plan, *group);
  flush(runs, runs_file, true);
  flush(aggregated, aggregate_file, true);
  runs_file.commit();
  aggregate_file.commit();
  return counts;
}

}  // namespace obs_track::sweep
