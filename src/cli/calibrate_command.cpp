// obs_track calibrate SPEC.yaml -o DIR [--algorithm A] [--max-evaluations N] [--resume] [-j N] [--force]
// Fits the settings a paper leaves unstated to its published table: a derivative-free search
// (NLopt) over the parameters of a calibration file, each point a table's worth of runs over
// the seeds, scored by the log distance to the paper's cells (src/obs_track/calibration/,
// docs/guide/calibration.md). Writes DIR/evaluations.csv as it goes, and at the end
// cells.csv, best.csv and summary.csv (the mark of a complete set). With --resume the evaluations
// already in DIR/evaluations.csv are taken from it (the search is deterministic).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <optional>

#include "command_work_limit.hpp"
#include "commands.hpp"
#include "obs_track/calibration/calibration_log.hpp"
#include "obs_track/calibration/calibration_run.hpp"
#include "obs_track/io/calibration_file.hpp"
#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/lock_file.hpp"
#include "obs_track/io/output_directory.hpp"
#include "obs_track/io/scenario_loader.hpp"

namespace obs_track::cli {

namespace {

struct CalibrateOptions {
  std::string spec;
  std::string out_dir;
  std::string algorithm;     // overrides search.algorithm
  int max_evaluations = 0;   // > 0: overrides search.max_evaluations
  bool resume = false;
  int jobs = 0;
  bool force = false;
};

int run(const CalibrateOptions& o) {
  if (!jobs_ok("calibrate", o.jobs)) return kExitBadInput;
  calibration::CalibrationSpec spec;
  std::vector<Scenario> scenarios;
  try {
    spec = calibration::load_calibration_spec(o.spec);
    for (const std::string& path : spec.scenario_paths) scenarios.push_back(io::load_scenario(path, spec.settings));
  } catch (const io::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  if (!o.algorithm.empty()) {
    bool known = false;
    for (calibration::Algorithm a : calibration::kAlgorithms)
      if (o.algorithm == calibration::to_string(a)) {
        spec.search.algorithm = a;
        known = true;
      }
    if (!known) {
      std::cerr << "obs_track calibrate: --algorithm " << o.algorithm << ": expected one of sbplx, bobyqa, neldermead\n";
      return kExitBadInput;
    }
    if (spec.search.algorithm == calibration::Algorithm::bobyqa && spec.space.size() == 1) {
      std::cerr << "obs_track calibrate: --algorithm bobyqa needs at least 2 parameters\n";
      return kExitBadInput;
    }
  }
  if (o.max_evaluations != 0) {
    if (o.max_evaluations < 1 || o.max_evaluations > calibration::kMaxEvaluations) {
      std::cerr << "obs_track calibrate: --max-evaluations " << o.max_evaluations << ": expected 1 to "
                << calibration::kMaxEvaluations << "\n";
      return kExitBadInput;
    }
    spec.search.max_evaluations = o.max_evaluations;
  }
  // Without parameters the table is evaluated once, whatever max_evaluations says.
  const int evaluations = spec.space.size() == 0 ? 1 : spec.search.max_evaluations;
  const double runs_each = static_cast<double>(spec.seeds.size()) * evaluations;
  if (!within_work_limit("calibrate", scenarios, runs_each, o.force)) return kExitBadInput;

  const std::filesystem::path dir(o.out_dir);
  std::optional<io::LockFile> lock;
  try {
    io::check_output_directory(dir);
    lock.emplace(io::lock_output_directory(dir));
    // An earlier set's mark goes first: the log that grows below is not that set's.
    std::filesystem::remove(dir / "summary.csv");
  } catch (const std::exception& e) {
    std::cerr << "obs_track calibrate: " << e.what() << '\n';
    return kExitFailure;
  }

  // --resume: the evaluations an earlier run of this file logged in DIR are not run again.
  std::vector<calibration::LoggedEvaluation> replay;
  if (o.resume && std::filesystem::exists(dir / "evaluations.csv")) {
    try {
      std::ifstream in(dir / "evaluations.csv", std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      replay = calibration::read_evaluations_csv(spec, text.str());
    } catch (const std::exception& e) {
      std::cerr << "obs_track calibrate: --resume: " << (dir / "evaluations.csv").string() << ": " << e.what() << '\n';
      return kExitBadInput;
    }
    std::fprintf(stderr, "calibrate %s: resuming from %zu logged evaluations\n", spec.name.c_str(), replay.size());
  }

  calibration::CalibrationResult result;
  try {
    const int total = spec.search.max_evaluations;
    result = calibration::run_calibration(spec, o.jobs, [&](const calibration::CalibrationResult& so_far) {
      const calibration::EvaluationRecord& e = so_far.evaluations.back();
      const calibration::EvaluationRecord& b = so_far.evaluations[so_far.best];
      std::fprintf(stderr, "calibrate %s: evaluation %d/%d, distance %.6f (best %.6f at %d), %d runs failed, %.1f s\n",
                   spec.name.c_str(), e.index, spec.space.size() ? total : 1, e.distance.distance,
                   b.distance.distance, b.index, e.runs_failed, e.wall_time_s);
      if (e.runs_failed > 0) std::fprintf(stderr, "  first failure: %s\n", e.first_error.c_str());
      io::write_file_atomic(dir / "evaluations.csv", calibration::evaluations_csv(spec, so_far));
    }, replay);
  } catch (const io::WriteError& e) {
    std::cerr << "obs_track calibrate: cannot write results: " << e.what() << '\n';
    return kExitFailure;
  } catch (const io::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "obs_track calibrate: " << e.what() << '\n';
    return kExitFailure;
  }
  try {
    io::write_files_atomic({{dir / "cells.csv", calibration::cells_csv(spec, result)},
                            {dir / "best.csv", calibration::best_csv(spec, result)},
                            {dir / "evaluations.csv", calibration::evaluations_csv(spec, result)},
                            {dir / "summary.csv", calibration::summary_csv(spec, result)}});
  } catch (const std::exception& e) {
    std::cerr << "obs_track calibrate: cannot write results: " << e.what() << '\n';
    return kExitFailure;
  }
  const calibration::EvaluationRecord& best = result.evaluations[result.best];
  std::printf("%s: %zu evaluations (%s), distance %.6f at the start, %.6f at evaluation %d, %.1f s -> %s\n",
              spec.name.c_str(), result.evaluations.size(), result.stop_reason.c_str(),
              result.evaluations.front().distance.distance, best.distance.distance, best.index, result.wall_time_s,
              o.out_dir.c_str());
  for (std::size_t i = 0; i < spec.space.size(); ++i)
    std::printf("  %s = %s (start %s)\n", spec.space.parameters()[i].key.c_str(),
                spec.space.value_text(i, best.values[i]).c_str(),
                spec.space.value_text(i, spec.space.parameters()[i].start).c_str());
  int failed = 0;
  for (const auto& e : result.evaluations) failed += e.runs_failed;
  return failed == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Action add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Fit unstated settings to a paper's table: a derivative-free search over a calibration file's parameters");
  cmd->add_option("spec", o->spec, "Calibration YAML file (docs/guide/calibration.md)")->required();
  cmd->add_option("-o,--output", o->out_dir, "Output directory (created if missing)")->required();
  cmd->add_option("--algorithm", o->algorithm, "Override the file's search.algorithm: sbplx, bobyqa or neldermead");
  cmd->add_option("--max-evaluations", o->max_evaluations, "Override the file's search.max_evaluations");
  cmd->add_flag("--resume", o->resume,
                "Take the evaluations DIR/evaluations.csv already logged for this file instead of running them again");
  add_force_option(*cmd, o->force);
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: all cores)");
  return [o] { return run(*o); };
}

}  // namespace obs_track::cli
