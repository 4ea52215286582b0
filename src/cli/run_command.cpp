// obs_track run SCENARIO -o DIR [--seed N] [--set key.path=value ...]

#include <filesystem>
#include <iostream>
#include <optional>

#include "command_work_limit.hpp"
#include "commands.hpp"
#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/lock_file.hpp"
#include "obs_track/io/output_directory.hpp"
#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/team_writer.hpp"
#include "obs_track/io/timeseries_writer.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/team_record.hpp"

namespace obs_track::cli {

namespace {

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  std::optional<std::string> seed;  // checked by parse_seed_option
  std::vector<std::string> overrides;
  bool force = false;
};

// A team's run (sim/team_record.hpp): timeseries.csv (the team's rows), trackers.csv (every
// tracker's, long form), summary.csv (one row: the team's columns, then each tracker's), and
// scenario.yaml, published as one set as a tracker's are.
int run_team_files(const RunOptions& o, const Scenario& sc, const std::filesystem::path& dir,
                   io::CreatedDirectories& created, std::optional<io::LockFile>& lock) {
  std::optional<io::TeamFilesWriter> files;
  TeamResult result;
  try {
    files.emplace(dir);
    result = run_team(sc, *files);
    for (const RunResult& r : result.trackers) check_finite(r.metrics, r.labels.barrier_names);
  } catch (const io::WriteError& e) {
    std::cerr << "obs_track run: cannot write results: " << e.what() << '\n';
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << o.scenario << ": run failed (seed " << sc.noise.seed << "): " << e.what() << '\n';
    files.reset();
    lock.reset();
    io::remove_created(created);
    return kExitRunFailed;
  }
  for (std::size_t i = 0; i < result.trackers.size(); ++i) {
    if (!result.trackers[i].health.ok())
      std::cerr << o.scenario << ": warning: tracker " << i + 1 << ": numerical health check failed (seed "
                << sc.noise.seed << "); recorded in summary.csv (tracker" << i + 1 << "_health_*)\n";
  }
  try {
    files->finish();
    io::write_files_atomic({{dir / "scenario.yaml", io::scenario_to_yaml(sc)},
                            {dir / "summary.csv", io::team_summary_header(result) +
                                                      io::team_summary_line(o.scenario, sc.noise.seed, result)}},
                           [&] { files->commit(); });
  } catch (const std::exception& e) {
    std::cerr << "obs_track run: cannot write results: " << e.what() << '\n';
    return kExitFailure;
  }
  const TeamMetrics& m = result.metrics;
  std::printf("%s seed %llu: %d trackers (%s), target err mean %.4f m (worst tracker %.4f m), pursuit err mean "
              "%.4f m, messages %d (%d bytes), separation min %.4f m, wall %.4f s -> %s\n",
              o.scenario.c_str(), static_cast<unsigned long long>(sc.noise.seed), static_cast<int>(m.trackers),
              result.labels.estimation.c_str(), m.target_err_mean_m, m.target_err_worst_m, m.pursuit_err_mean_m,
              static_cast<int>(m.messages_sent), static_cast<int>(m.bytes_sent), m.separation_min_m, m.wall_time_s,
              o.out_dir.c_str());
  return kExitOk;
}

int run(const RunOptions& o) {
  Scenario sc;
  try {
    sc = io::load_scenario(o.scenario, o.overrides, limit_policy(o.force));
  } catch (const io::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  if (o.seed && !parse_seed_option("run", *o.seed, sc.noise.seed)) return kExitBadInput;
  if (!within_work_limit("run", {sc}, 1.0, o.force)) return kExitBadInput;
  // An unwritable or full output directory is found now, not after the run.
  const std::filesystem::path dir(o.out_dir);
  // An output never replaces an input: `run out/scenario.yaml -o out` would overwrite the
  // scenario it reads (a resolved one, rerun in place).
  try {
    io::refuse_output_onto_input({dir / "scenario.yaml", dir / "summary.csv", dir / "timeseries.csv", dir / "trackers.csv"},
                                 {o.scenario});
  } catch (const std::exception& e) {
    std::cerr << "obs_track run: " << e.what() << '\n';
    return kExitBadInput;
  }
  io::CreatedDirectories created;
  try {
    created = io::check_output_directory(dir);
  } catch (const std::exception& e) {
    std::cerr << "obs_track run: " << e.what() << '\n';
    return kExitFailure;
  }
  // Two commands writing into one directory at once would mix their files.
  std::optional<io::LockFile> lock;
  try {
    lock.emplace(io::lock_output_directory(dir));
  } catch (const std::exception& e) {
    io::remove_created(created);
    std::cerr << "obs_track run: " << e.what() << '\n';
    return kExitFailure;
  }

  // The timeseries is streamed to its temporary as the run goes (io/timeseries_writer.hpp) and
  // renamed into place only once everything else is computed; a failed or killed run leaves no
  // partial file under a final name.
  auto cannot_write = [&](const std::exception& e) {
    std::cerr << "obs_track run: cannot write results: " << e.what() << '\n';
    return kExitFailure;
  };
  if (sc.is_team()) return run_team_files(o, sc, dir, created, lock);
  std::optional<io::TimeseriesWriter> timeseries;
  RunResult result;
  try {
    timeseries.emplace(dir / "timeseries.csv");
    result = run_closed_loop(sc, *timeseries);
    check_finite(result.metrics, result.labels.barrier_names);  // exit 0 promises finite results
  } catch (const io::WriteError& e) {
    return cannot_write(e);
  } catch (const std::exception& e) {  // RunError; or std::bad_alloc for a run that --force let be too big
    std::cerr << o.scenario << ": run failed (seed " << sc.noise.seed << "): " << e.what() << '\n';
    timeseries.reset();           // removes the temporary
    lock.reset();                 // removes its lock file
    io::remove_created(created);  // ours and still empty (parents included): leave no trace of the run
    return kExitRunFailed;
  }
  const RunMetrics& metrics = result.metrics;
  if (!result.health.ok()) {
    const RunHealth& h = result.health;
    std::cerr << o.scenario << ": warning: numerical health check failed (seed " << sc.noise.seed
              << "): covariance not SPD at " << h.covariance_failures << " samples (first " << h.first_covariance_failure_step
              << "), barrier violated at " << h.barrier_violations << " solved steps (worst " << h.barrier_residual_min
              << "), rotation drift " << h.rotation_drift_max << "; recorded in summary.csv (health_*)\n";
  }

  // The three files are one set (io::write_files_atomic): the small ones are written and flushed
  // to temporaries first (a full disk there leaves an earlier run's set whole), then
  // summary.csv, the mark of a complete set, is removed, the streamed timeseries committed and
  // the others renamed, summary.csv last: a summary.csv that exists belongs with its neighbours.
  try {
    io::SummaryRow row{o.scenario, result.labels, sc.noise.seed, metrics};
    timeseries->finish();
    io::write_files_atomic({{dir / "scenario.yaml", io::scenario_to_yaml(sc)},
                            {dir / "summary.csv", io::summary_csv_header() + io::summary_csv_line(row)}},
                           [&] { timeseries->commit(); });
  } catch (const std::exception& e) {
    return cannot_write(e);
  }
  std::printf("%s seed %llu: est err max/mean %.4f/%.4f m, track err min/max/mean %.4f/%.4f/%.4f m, "
              "obs score %.2f s, infeasible %d, wall %.4f s -> %s\n",
              o.scenario.c_str(), static_cast<unsigned long long>(sc.noise.seed), metrics.est_err_max_m,
              metrics.est_err_mean_m, metrics.track_err_min_m, metrics.track_err_max_m, metrics.track_err_mean_m,
              metrics.obs_score_s, static_cast<int>(metrics.filter_infeasible_steps), metrics.wall_time_s,
              o.out_dir.c_str());
  return kExitOk;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate one scenario; write summary.csv, timeseries.csv, scenario.yaml");
  cmd->add_option("scenario", opts->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", opts->out_dir, "Output directory (created if missing)")->required();
  cmd->add_option("--seed", opts->seed, "Override the scenario's noise seed");
  add_set_option(*cmd, opts->overrides);
  add_force_option(*cmd, opts->force);
  return [opts] { return run(*opts); };
}

}  // namespace obs_track::cli
