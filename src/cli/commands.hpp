#pragma once
// The subcommands of the obs_track executable. Each registers its options on the app and
// returns the process exit code when run.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario_limits.hpp"

namespace obs_track::cli {

// Exit codes shared by all subcommands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // output could not be written
inline constexpr int kExitBadInput = 2;    // bad command line, scenario file or value
inline constexpr int kExitRunFailed = 3;   // an integrator or solver failure during a run

using Action = std::function<int()>;

// The repeatable "--set key.path=value" option of every subcommand that reads scenarios. One
// value per occurrence, so that it never swallows the positional scenario arguments after it.
inline void add_set_option(CLI::App& cmd, std::vector<std::string>& overrides) {
  cmd.add_option("--set", overrides, "Override a scenario value: key.path=value, the value in YAML (repeatable)")
      ->expected(1)
      ->take_all();
}

// "--force": lift the limits of scenario_limits.hpp (run length, optimiser sizes, work per
// command) for a user who means to spend the time and memory.
inline void add_force_option(CLI::App& cmd, bool& force) {
  cmd.add_flag("--force", force, "Run even what exceeds the limits on run length, solver sizes and total work");
}

// -j: threads beyond this many cannot be the machine's cores (the largest nodes have a few
// hundred), and each costs a stack; a typo such as -j 1000000 would abort creating them.
inline constexpr int kMaxJobs = 1024;

// "-j N": 0 (all cores) to kMaxJobs; false after saying why.
bool jobs_ok(const char* command, int jobs);

// "--seed N": a whole number in [0, 2^64 - 1], as noise.seed takes it; false after saying why.
bool parse_seed_option(const char* command, const std::string& text, std::uint64_t& seed);

inline LimitPolicy limit_policy(bool force) { return force ? LimitPolicy::lift : LimitPolicy::enforce; }

Action add_run_command(CLI::App& app);
Action add_validate_command(CLI::App& app);
Action add_table_command(CLI::App& app);
Action add_keys_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_sweep_command(CLI::App& app);
Action add_collect_command(CLI::App& app);
Action add_calibrate_command(CLI::App& app);

}  // namespace obs_track::cli
