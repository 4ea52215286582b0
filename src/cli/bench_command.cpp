// obs_track bench SCENARIO... [--runs N]
// Times whole runs (single thread) and the per-step cost of each part of the loop; prints
// medians over the runs. After every run it also times the integrator's floor of that run (the
// plant alone under the run's recorded inputs, sim/integration_floor.hpp) and prints the run's
// time over it. A benchmark, not a test: nothing here asserts a time.
//
// With --process the run is timed as a user sees it: `obs_track run SCENARIO -o DIR` as a whole
// process (start-up, reading, the loop, writing every output), against the bare-integration
// program obs_track_floor (src/floor/floor_main.cpp: the same scenario's plant under the run's
// recorded inputs, nothing else) as a whole process; CPU time (user + sys) of each child from
// wait4, the two in turn (A B A B ...) after a warm-up each, medians and the median of the pair
// by pair ratios.

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command_work_limit.hpp"
#include "commands.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/comparison_pairs.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/integration_floor.hpp"
#include "obs_track/sim/team_record.hpp"

namespace obs_track::cli {

namespace {

struct BenchOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> overrides;
  int runs = 11;
  bool force = false;
  bool process = false;
  std::string floor_program;  // --floor; default: obs_track_floor beside this executable
};

// What the floor needs of a run: its initial state and the input applied at every sample.
class InputRecorder final : public SampleSink {
 public:
  void add(const SampleRecord& s) override {
    if (inputs.empty()) initial_state = s.true_state;
    inputs.push_back(s.u);
  }
  Eigen::VectorXd initial_state;
  std::vector<Eigen::VectorXd> inputs;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A team's runs: the team's wall time and each part's cost per sample, summed over its trackers
// and per tracker; with teams of three or more sizes, the least-squares line of the cost per
// simulated second against the number of trackers and its residuals (the cost is linear in N when
// every tracker's loop is its own).
int bench_teams(const BenchOptions& o, const std::vector<Scenario>& scenarios) {
  std::printf("%-44s %5s %8s %10s %10s %10s %10s %10s %10s %12s %10s\n", "scenario", "runs", "trackers", "run_ms",
              "min_ms", "integr_us", "ekf_us", "nominal_us", "filter_us", "ms_per_sim_s", "joint_us");
  std::vector<double> sizes, per_second;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const Scenario& sc = scenarios[k];
    std::vector<double> total, integ, est, nom, filt, joint;
    for (int i = 0; i < o.runs; ++i) {
      DiscardingTeamSink sink;
      TeamResult r;
      try {
        r = run_team(sc, sink);
      } catch (const std::exception& e) {
        std::cerr << o.scenarios[k] << ": run failed: " << e.what() << '\n';
        return kExitRunFailed;
      }
      const double steps = std::max(1.0, std::round(sc.simulation.duration / sc.simulation.dt));
      double a = 0, b = 0, c = 0, d = 0;
      for (const RunResult& t : r.trackers) {
        a += t.timings.integration;
        b += t.timings.estimation;
        c += t.timings.nominal;
        d += t.timings.filter;
      }
      total.push_back(r.metrics.wall_time_s * 1e3);
      integ.push_back(a / steps * 1e6);
      est.push_back(b / steps * 1e6);
      nom.push_back(c / steps * 1e6);
      filt.push_back(d / steps * 1e6);
      joint.push_back(r.metrics.joint_solve_time_s / steps * 1e6);
    }
    const double n = static_cast<double>(sc.trackers.size());
    const double ms = median(total);
    sizes.push_back(n);
    per_second.push_back(ms / sc.simulation.duration);
    std::printf("%-44s %5d %8.0f %10.3f %10.3f %10.2f %10.2f %10.2f %10.2f %12.4f %10.2f\n", o.scenarios[k].c_str(),
                o.runs, n, ms, *std::min_element(total.begin(), total.end()), median(integ), median(est), median(nom),
                median(filt), per_second.back(), median(joint));
  }
  std::printf("run_ms: median wall time of a whole team run (the loop, not its files); *_us: median cost per sample\n"
              "summed over the trackers; ms_per_sim_s: run_ms per simulated second; joint_us: the joint solve of the\n"
              "team's barriers per sample (team.barrier_solve: joint; 0 per tracker).\n");
  std::vector<double> distinct = sizes;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() >= 3) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      mx += sizes[i];
      my += per_second[i];
    }
    mx /= static_cast<double>(sizes.size());
    my /= static_cast<double>(sizes.size());
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      sxy += (sizes[i] - mx) * (per_second[i] - my);
      sxx += (sizes[i] - mx) * (sizes[i] - mx);
    }
    const double slope = sxy / sxx, intercept = my - slope * mx;
    double worst = 0, ss = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const double r = per_second[i] - (intercept + slope * sizes[i]);
      worst = std::max(worst, std::abs(r) / per_second[i]);
      ss += r * r;
      syy += (per_second[i] - my) * (per_second[i] - my);
    }
    std::printf("cost per simulated second = %.4f + %.4f N ms (least squares over %zu teams), R^2 %.4f, "
                "largest residual %.1f %% of its point\n",
                intercept, slope, sizes.size(), syy > 0 ? 1.0 - ss / syy : 1.0, 100.0 * worst);
  }
  return kExitOk;
}

// One child process: its CPU time (user + sys, from wait4) and wall time, in seconds.
struct ChildTime {
  double cpu = 0.0;
  double wall = 0.0;
  int status = -1;
};

extern "C" char** environ;

ChildTime time_child(const std::vector<std::string>& argv, const std::string& out_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  ChildTime t;
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int err = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  struct rusage usage {};
  if (wait4(pid, &t.status, 0, &usage) != pid) throw std::runtime_error("cannot wait for " + argv[0]);
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return t;
}

std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("obs_track") : p.string();
}

// One column of a summary.csv that `obs_track run` wrote (NaN when it is not there).
double summary_value(const std::filesystem::path& file, const std::string& column) {
  std::ifstream in(file);
  std::string head, row;
  if (!std::getline(in, head) || !std::getline(in, row)) return NAN;
  std::istringstream h(head), r(row);
  std::string name, cell;
  while (std::getline(h, name, ',') && std::getline(r, cell, ','))
    if (name == column) return std::strtod(cell.c_str(), nullptr);
  return NAN;
}

std::string hex_row(const Eigen::VectorXd& v) {
  std::string row;
  char buf[64];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%a", i ? " " : "", v[i]);
    row += buf;
  }
  return row;
}

// bench --process: see the header comment.
int bench_processes(const BenchOptions& o, const std::vector<Scenario>& scenarios) {
  const std::string self = self_executable();
  const std::string floor = o.floor_program.empty()
                                ? (std::filesystem::path(self).parent_path() / "obs_track_floor").string()
                                : o.floor_program;
  if (access(floor.c_str(), X_OK) != 0) {
    std::cerr << "obs_track bench --process: needs the bare-integration program '" << floor
              << "' (built beside obs_track in the build tree, not installed; or give --floor PATH)\n";
    return kExitBadInput;
  }
  std::error_code ec;
  char pattern[] = "/tmp/obs_track_bench_XXXXXX";
  if (mkdtemp(pattern) == nullptr) {
    std::cerr << "obs_track bench --process: cannot make a temporary directory: " << std::strerror(errno) << '\n';
    return kExitFailure;
  }
  const std::filesystem::path tmp(pattern);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code e;
      std::filesystem::remove_all(dir, e);
    }
  } cleanup{tmp};
  std::printf("%-44s %5s %11s %13s %7s %10s %11s %13s %10s %9s %13s\n", "scenario", "runs", "run_cpu_ms",
              "floor_cpu_ms", "ratio", "ratio_bare", "run_wall_ms", "floor_wall_ms", "integr_ms", "loop_ms",
              "floor_pre_ms");
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const std::string& path = o.scenarios[k];
    // The inputs the run applies, recorded in process (the same scenario and seed give the same).
    InputRecorder recorder;
    RunResult r;
    try {
      r = run_closed_loop(scenarios[k], recorder);
    } catch (const std::exception& e) {
      std::cerr << path << ": run failed: " << e.what() << '\n';
      return kExitRunFailed;
    }
    recorder.inputs.pop_back();  // the last sample's input is never applied
    const FloorResult in_process = integrate_recorded_inputs(scenarios[k], recorder.initial_state, recorder.inputs);
    const std::string inputs = (tmp / "inputs.txt").string();
    {
      std::ofstream f(inputs);
      f << hex_row(recorder.initial_state) << '\n';
      for (const Eigen::VectorXd& u : recorder.inputs) f << hex_row(u) << '\n';
      if (!f) {
        std::cerr << "obs_track bench --process: cannot write " << inputs << '\n';
        return kExitFailure;
      }
    }
    std::vector<std::string> floor_argv = {floor, path, inputs};
    for (const std::string& ov : o.overrides) floor_argv.push_back(ov);
    std::vector<double> run_cpu, floor_cpu, ratio, ratio_bare, run_wall, floor_wall, floor_setup, run_loop;
    for (int i = -1; i < o.runs; ++i) {  // i = -1: the warm-up of each, not counted
      const std::filesystem::path out = tmp / ("run" + std::to_string(i + 1));
      std::vector<std::string> run_argv = {self, "run", path, "-o", out.string()};
      for (const std::string& ov : o.overrides) {
        run_argv.push_back("--set");
        run_argv.push_back(ov);
      }
      const ChildTime a = time_child(run_argv, (tmp / "run.out").string());
      const ChildTime b = time_child(floor_argv, (tmp / "floor.out").string());
      if (!WIFEXITED(a.status) || WEXITSTATUS(a.status) != 0 || !WIFEXITED(b.status) || WEXITSTATUS(b.status) != 0) {
        std::cerr << path << ": a timed process failed (run exit " << a.status << ", floor exit " << b.status << ")\n";
        return kExitRunFailed;
      }
      const double loop = summary_value(out / "summary.csv", "wall_time_s");
      std::filesystem::remove_all(out, ec);
      std::ifstream f(tmp / "floor.out");
      std::string state, setup;
      std::getline(f, state);
      std::getline(f, setup);
      if (i == -1) {
        // The floor process integrated what the run integrated: its final state is the in-process floor's.
        if (state != hex_row(in_process.final_state)) {
          std::cerr << path << ": the floor process's final state differs from the in-process floor's\n";
          return kExitRunFailed;
        }
        continue;
      }
      // setup: the floor's CPU seconds at the start of main, then before integrating.
      char* end = nullptr;
      const double started = std::strtod(setup.c_str(), &end);
      const double read = std::strtod(end, nullptr);
      floor_setup.push_back(read * 1e3);
      run_loop.push_back(loop * 1e3);
      // The floor with its reading taken out: a program that starts and integrates, nothing else.
      ratio_bare.push_back(a.cpu / (b.cpu - (read - started)));
      run_cpu.push_back(a.cpu * 1e3);
      floor_cpu.push_back(b.cpu * 1e3);
      ratio.push_back(b.cpu > 0 ? a.cpu / b.cpu : NAN);
      run_wall.push_back(a.wall * 1e3);
      floor_wall.push_back(b.wall * 1e3);
    }
    std::printf("%-44s %5d %11.2f %13.2f %7.3f %10.3f %11.2f %13.2f %10.2f %9.2f %13.2f\n", path.c_str(), o.runs,
                median(run_cpu), median(floor_cpu), median(ratio), median(ratio_bare), median(run_wall),
                median(floor_wall), in_process.seconds * 1e3, median(run_loop), median(floor_setup));
  }
  std::printf("run_cpu_ms: median CPU time (user + sys) of `obs_track run SCENARIO -o DIR` as a whole process;\n"
              "floor_cpu_ms: the same of obs_track_floor, which reads the scenario and integrates the run's\n"
              "recorded inputs with the same CVODE settings and nothing else; ratio: median of run / floor,\n"
              "pair by pair (the two in turn after a warm-up each); ratio_bare: the same with the floor's\n"
              "reading of its scenario and inputs taken out of its CPU time (a program that starts and\n"
              "integrates, nothing else); *_wall_ms: medians of wall time;\n"
              "integr_ms: the bare integration alone, in this process; loop_ms: the run's closed loop (its\n"
              "summary's wall_time_s), the rest of run_cpu_ms being start-up, reading and writing;\n"
              "floor_pre_ms: the floor process's CPU before it integrates (start-up and reading).\n");
  return kExitOk;
}

int run(const BenchOptions& o) {
  if (o.runs < 1) {
    std::cerr << "obs_track bench: --runs must be at least 1\n";
    return kExitBadInput;
  }
  // Check every file before timing anything: all problems at once, and no half-finished table.
  std::vector<Scenario> scenarios;
  bool bad = false;
  for (const std::string& path : o.scenarios) {
    try {
      scenarios.push_back(io::load_scenario(path, o.overrides, limit_policy(o.force)));
    } catch (const io::ScenarioError& e) {
      std::cerr << e.what() << '\n';
      bad = true;
    }
  }
  if (bad) return kExitBadInput;
  if (!within_work_limit("bench", scenarios, o.process ? o.runs + 2.0 : o.runs, o.force)) return kExitBadInput;
  // Teams are timed on their own (bench_teams): a different table.
  std::vector<std::size_t> teams;
  for (std::size_t k = 0; k < scenarios.size(); ++k)
    if (scenarios[k].is_team()) teams.push_back(k);
  if (!teams.empty()) {
    if (teams.size() != scenarios.size()) {
      std::cerr << "obs_track bench: time teams (scenarios with trackers:) and single trackers in separate calls\n";
      return kExitBadInput;
    }
    if (o.process) {
      std::cerr << "obs_track bench: --process times one tracker's runs; time a team without it\n";
      return kExitBadInput;
    }
    return bench_teams(o, scenarios);
  }
  if (o.process) return bench_processes(o, scenarios);

  std::printf("%-44s %5s %10s %10s %9s %7s %10s %10s %10s %10s %10s %9s\n", "scenario", "runs", "run_ms", "min_ms",
              "floor_ms", "ratio", "integr_us", "ekf_us", "nominal_us", "filter_us", "control_us", "cvode_st");
  std::vector<double> run_median(scenarios.size()), control_median(scenarios.size());
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const std::string& path = o.scenarios[k];
    const Scenario& sc = scenarios[k];
    std::vector<double> total, floor_ms, ratio, integ, est, nom, filt, control;
    double steps_per_sample = 0.0;
    for (int i = 0; i < o.runs; ++i) {
      InputRecorder recorder;
      RunResult r;
      try {
        r = run_closed_loop(sc, recorder);
      } catch (const std::exception& e) {  // RunError; or std::bad_alloc past the limits under --force
        std::cerr << path << ": run failed: " << e.what() << '\n';
        return kExitRunFailed;
      }
      // The floor right after its run, so that a pair sees the same machine; the ratio is taken
      // pair by pair and its median printed.
      // The last sample's input is never applied: the run ends there.
      recorder.inputs.pop_back();
      FloorResult f;
      try {
        f = integrate_recorded_inputs(sc, recorder.initial_state, recorder.inputs);
      } catch (const std::exception& e) {
        std::cerr << path << ": the floor's integration failed: " << e.what() << '\n';
        return kExitRunFailed;
      }
      const double steps = static_cast<double>(std::max<std::size_t>(1, recorder.inputs.size()));
      total.push_back(r.timings.total * 1e3);
      floor_ms.push_back(f.seconds * 1e3);
      ratio.push_back(r.timings.total / f.seconds);
      integ.push_back(r.timings.integration / steps * 1e6);
      est.push_back(r.timings.estimation / steps * 1e6);
      nom.push_back(r.timings.nominal / steps * 1e6);
      filt.push_back(r.timings.filter / steps * 1e6);
      control.push_back((r.timings.nominal + r.timings.filter) / steps * 1e6);
      steps_per_sample = static_cast<double>(r.integrator.steps) / steps;
    }
    run_median[k] = median(total);
    control_median[k] = median(control);
    std::printf("%-44s %5d %10.3f %10.3f %9.3f %7.3f %10.2f %10.2f %10.2f %10.2f %10.2f %9.1f\n", path.c_str(),
                o.runs, run_median[k], *std::min_element(total.begin(), total.end()), median(floor_ms), median(ratio),
                median(integ), median(est), median(nom), median(filt), control_median[k], steps_per_sample);
  }
  std::printf("run_ms: median wall time of a whole run; floor_ms: median wall time of the bare integration of\n"
              "the run's recorded inputs (same CVODE settings, root function and re-initialisation per sample);\n"
              "ratio: median of run / floor, pair by pair; *_us: median per-step cost (one control sample);\n"
              "control_us: nominal + filter; cvode_st: CVODE steps per sample.\n");
  // Table III's T3, from the medians: the paper reports the CBF's run time over the MPC's.
  for (const ComparisonPair& p : find_comparison_pairs(scenarios)) {
    const auto m = static_cast<std::size_t>(p.optimize), c = static_cast<std::size_t>(p.cbf);
    std::printf("T3 %s, CBF / MPC: run time %.4f (%.3f ms / %.3f ms), controller per step %.4f (%.2f us / %.2f us); "
                "paper (run time): %s\n",
                to_string(p.vehicle), run_median[c] / run_median[m], run_median[c], run_median[m],
                control_median[c] / control_median[m], control_median[c], control_median[m],
                paper_run_time_text(p.vehicle).c_str());
  }
  return kExitOk;
}

}  // namespace

Action add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time runs: median wall time per run, its integrator floor and the per-step cost of each part");
  cmd->add_option("scenarios", o->scenarios, "Scenario YAML files")->required();
  cmd->add_option("--runs", o->runs, "Runs per scenario (median reported)")->capture_default_str();
  cmd->add_flag("--process", o->process,
                 "Time each run as a whole process (obs_track run) against the bare-integration program, CPU medians");
  cmd->add_option("--floor", o->floor_program, "The bare-integration program for --process (default: obs_track_floor beside obs_track)");
  add_set_option(*cmd, o->overrides);
  add_force_option(*cmd, o->force);
  return [o] { return run(*o); };
}

}  // namespace obs_track::cli
