// obs_track sweep SWEEP.yaml -o DIR [-j N] [--shard I/N] [--set key.path=value ...]
// Runs every run of a sweep file (io/sweep_file.hpp) that DIR does not hold finished yet,
// in parallel, each into DIR/<run>/, then writes DIR/runs.csv and DIR/aggregate.csv. With
// --shard it runs one share of the runs and leaves the tables to `obs_track collect DIR`.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>

#include "commands.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/team_writer.hpp"
#include "obs_track/io/timeseries_writer.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/team_record.hpp"
#include "obs_track/sweep/directory_lock.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/sweep/run_store.hpp"
#include "obs_track/sweep/team_outcome.hpp"
#include "obs_track/io/sweep_file.hpp"
#include "progress_line.hpp"

namespace obs_track::cli {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string sweep_file;
  std::string out_dir;
  int jobs = 0;
  std::string shard;
  std::vector<std::string> overrides;
  bool dry_run = false;
  bool force = false;
};

// Runs one planned run and stores it. Returns whether it finished ok; a failure to write is
// kept in `write_error` (the first one) and the run stays unfinished.
bool execute(const fs::path& dir, const sweep::SweepPlan& plan, const sweep::PlannedRun& run,
             const std::string& base_path, std::mutex& error_mutex, std::string& write_error,
             std::atomic<std::size_t>& stored) {
  auto keep_write_error = [&](const std::exception& e) {
    const std::lock_guard<std::mutex> guard(error_mutex);
    if (write_error.empty()) write_error = e.what();
  };
  std::optional<io::TimeseriesWriter> timeseries;
  // A write that fails (a full disk) leaves nothing of this attempt: the run's directory was
  // cleared before it (clear_unfinished), so all it holds is this attempt's, and it goes.
  auto discard_attempt = [&](const std::exception& e) {
    keep_write_error(e);
    timeseries.reset();  // its temporary first
    // False only when the run's place is not a real directory (a link, a file): nothing of ours
    // to remove there, and the attempt has already said why it failed.
    (void)sweep::clear_unfinished(dir, run);
  };
  if (!sweep::clear_unfinished(dir, run)) {
    keep_write_error(std::runtime_error("'" + sweep::run_directory(dir, run).string() +
                                        "' exists and is not a directory (a link or another file: never followed, "
                                        "written through or removed)"));
    return false;
  }
  Scenario scenario = sweep::run_scenario(plan, run);
  scenario.source_path = base_path;
  if (scenario.is_team()) {
    // A team's run (docs/model/teams.md): its files streamed as `obs_track run` writes them.
    std::optional<io::TeamFilesWriter> files;
    sweep::TeamOutcome team;
    try {
      if (plan.timeseries) {
        fs::create_directories(sweep::run_directory(dir, run));
        files.emplace(sweep::run_directory(dir, run));
      }
      DiscardingTeamSink discard;
      team = sweep::run_team_outcome(scenario, files ? static_cast<TeamSink&>(*files) : discard);
      if (!team.result) files.reset();
      sweep::store_team_run(dir, plan, run, scenario, files ? &*files : nullptr, team);
      ++stored;
    } catch (const std::exception& e) {
      keep_write_error(e);
      files.reset();
      (void)sweep::clear_unfinished(dir, run);
      return false;
    }
    return team.result.has_value();
  }
  BatchOutcome outcome;
  // The timeseries is streamed into the run's directory as the run goes (io/timeseries_writer.hpp)
  // and renamed into place by store_run; without one, the run keeps no rows at all.
  try {
    if (plan.timeseries) {
      fs::create_directories(sweep::run_directory(dir, run));
      timeseries.emplace(sweep::run_directory(dir, run) / "timeseries.csv");
    }
  } catch (const std::exception& e) {
    discard_attempt(e);
    return false;
  }
  try {
    DiscardingSink discard;
    SampleSink& rows = timeseries ? static_cast<SampleSink&>(*timeseries) : discard;
    RunResult result = run_closed_loop(scenario, rows);
    check_finite(result.metrics, result.labels.barrier_names);  // exit 0 promises finite results
    outcome.metrics = result.metrics;
    outcome.labels = std::move(result.labels);
  } catch (const io::WriteError& e) {
    discard_attempt(e);  // the run stays unfinished
    return false;
  } catch (const std::exception& e) {
    outcome.error = e.what();
    timeseries.reset();
  }
  try {
    sweep::store_run(dir, plan, run, scenario, timeseries ? &*timeseries : nullptr, outcome);
    ++stored;
  } catch (const std::exception& e) {
    discard_attempt(e);
  }
  return outcome.metrics.has_value();
}

// Runs the checks (or the set-up) of a sweep's directory: nullopt when they pass, else the exit
// code after reporting: 2 for a directory that holds another sweep's plan, 1 for anything else
// (a lock held, a path that is not a directory). The dry run and the real sweep share it, so
// they give the same verdict.
template <class Checks>
std::optional<int> refusal_of(Checks checks) {
  try {
    checks();
    return std::nullopt;
  } catch (const sweep::PlanMismatch& e) {
    std::cerr << "obs_track sweep: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "obs_track sweep: " << e.what() << '\n';
    return kExitFailure;
  }
}

// The sweep's directory when this command created it (not a shard's: other shards may write
// there too): removed again, whole, when the command fails with nothing stored in it (a full
// disk at plan.csv or at every run), so that the failure leaves nothing new behind.
struct NewDirectory {
  fs::path dir;
  bool created = false;
  bool remove = false;
  ~NewDirectory() {
    if (!created || !remove) return;
    std::error_code ignored;
    if (fs::is_directory(fs::symlink_status(dir, ignored))) fs::remove_all(dir, ignored);
  }
};

int run(const SweepOptions& o) {
  std::error_code ignored_error;
  if (!jobs_ok("sweep", o.jobs)) return kExitBadInput;
  std::optional<sweep::Shard> shard;
  if (!o.shard.empty()) {
    shard = sweep::parse_shard(o.shard);
    if (!shard) {
      std::cerr << "obs_track sweep: --shard " << o.shard << ": expected I/N with 1 <= I <= N, as in 2/8\n";
      return kExitBadInput;
    }
  }
  sweep::SweepSpec spec;
  sweep::SweepPlan plan;
  try {
    spec = sweep::load_sweep_spec(o.sweep_file);
    plan = sweep::plan_sweep(spec, o.overrides, o.force ? LimitPolicy::lift : LimitPolicy::enforce);
  } catch (const io::ScenarioError& e) {
    for (const std::string& line : e.errors()) std::cerr << line << '\n';
    return kExitBadInput;
  }

  const fs::path dir(o.out_dir);
  if (o.dry_run) {
    // The real sweep's checks, in its order, without writing anything: the same refusal (or
    // none) with the same message and exit code.
    if (const std::optional<int> refused = refusal_of([&] {
          std::error_code error;
          if (fs::exists(dir, error) && !fs::is_directory(dir, error))
            throw std::runtime_error("cannot create directory '" + o.out_dir + "': it exists and is not a directory");
          sweep::DirectoryLock::check_free(dir, shard);
          sweep::check_plan(dir, plan);
          if (shard && fs::is_directory(dir, error)) sweep::check_sharding(dir, *shard, false);
        }))
      return *refused;
    std::size_t finished = 0;
    try {
      for (const sweep::PlannedRun& r : plan.runs) finished += sweep::run_finished(dir, plan, r);
    } catch (const std::exception& e) {  // as the real sweep: a result.csv that cannot be read
      std::cerr << "obs_track sweep: " << e.what() << '\n';
      return kExitFailure;
    }
    std::printf("%s: %zu runs (%zu grid points x %zu seeds), %zu already finished in %s\n", spec.name.c_str(),
                plan.runs.size(), plan.groups.size(), plan.runs.size() / std::max<std::size_t>(1, plan.groups.size()),
                finished, o.out_dir.c_str());
    return kExitOk;
  }
  // Declared before the lock, so that it acts once the lock is released.
  NewDirectory created{dir, !shard && !fs::exists(fs::symlink_status(dir, ignored_error))};
  std::optional<sweep::DirectoryLock> lock;
  if (const std::optional<int> refused = refusal_of([&] {
        lock.emplace(sweep::DirectoryLock::acquire(dir, shard));
        sweep::prepare_plan(dir, plan);
        if (shard) sweep::check_sharding(dir, *shard, true);
        if (!shard) sweep::remove_temporaries(dir);  // only a whole sweep owns DIR's own files
      })) {
    if (*refused == kExitFailure) created.remove = true;  // plan.csv not written (a full disk): nothing stays
    return *refused;
  }

  // The runs still to do, by index (the runs themselves are made on demand: run_plan.hpp).
  std::vector<std::size_t> todo;
  std::size_t mine = 0;
  try {
    for (const sweep::PlannedRun& r : plan.runs) {
      if (shard && !shard->contains(r)) continue;
      ++mine;
      if (sweep::run_finished(dir, plan, r)) continue;
      // A result.csv that is there but does not count (another plan's, edited, or with a number
      // that does not read back) is said, and its run done again.
      if (const std::optional<std::string> problem = sweep::result_problem(dir, plan, r))
        std::cerr << "obs_track sweep: " << *problem << "; the run is done again\n";
      todo.push_back(r.index);
    }
  } catch (const std::exception& e) {  // a run's result.csv that cannot be read (not a regular file, too big)
    std::cerr << "obs_track sweep: " << e.what() << '\n';
    return kExitFailure;
  }
  const std::string label = shard ? "sweep shard " + o.shard : "sweep";
  ProgressLine progress(label, mine, mine - todo.size(), ::isatty(STDERR_FILENO) == 1);
  std::mutex error_mutex;
  std::string write_error;
  std::atomic<std::size_t> failed_now{0}, stored{0};
  parallel_for(todo.size(), o.jobs, [&](std::size_t i) {
    const bool ok = execute(dir, plan, plan.runs[todo[i]], spec.base_path, error_mutex, write_error, stored);
    if (!ok) ++failed_now;
    progress.run_finished(ok);
  });
  progress.finish();
  if (!write_error.empty()) {
    std::cerr << "obs_track sweep: cannot write results: " << write_error << '\n';
    // A directory this command made, holding no stored run: nothing of it is worth keeping.
    if (stored == 0) created.remove = true;
    return kExitFailure;
  }
  if (shard) {
    std::printf("%s: %zu runs (%zu were already finished), %zu failed now -> %s; merge the shards with "
                "`obs_track collect %s`\n",
                label.c_str(), mine, mine - todo.size(), failed_now.load(), o.out_dir.c_str(), o.out_dir.c_str());
    return failed_now == 0 ? kExitOk : kExitRunFailed;
  }
  sweep::CollectCounts counts;
  try {
    counts = sweep::collect_tables(dir);
  } catch (const std::exception& e) {
    std::cerr << "obs_track sweep: " << e.what() << '\n';
    return kExitFailure;
  }
  std::printf("%s: %zu runs, %zu ok, %zu failed%s -> %s/runs.csv, %s/aggregate.csv\n", spec.name.c_str(),
              plan.runs.size(), counts.ok, counts.failed,
              counts.failed > 0 ? " (their errors: runs.csv's status and error columns)" : "", o.out_dir.c_str(),
              o.out_dir.c_str());
  return counts.failed == 0 && counts.missing == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a sweep file's grid of runs (resumable); write DIR/<run>/, DIR/runs.csv, DIR/aggregate.csv");
  cmd->add_option("sweep", o->sweep_file, "Sweep YAML file (base scenario, seeds, axes)")->required();
  cmd->add_option("-o,--output", o->out_dir, "Output directory (created if missing; a rerun resumes it)")->required();
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: all cores)");
  cmd->add_option("--shard", o->shard, "Run only shard I of N (1-based), as in 2/8; merge with obs_track collect");
  add_set_option(*cmd, o->overrides);
  cmd->add_flag("--force", o->force, "Run even what exceeds the limits on run length, solver sizes and total work");
  cmd->add_flag("--dry-run", o->dry_run, "Check the sweep file and count the runs (and those finished); run nothing");
  return [o] { return run(*o); };
}

}  // namespace obs_track::cli
