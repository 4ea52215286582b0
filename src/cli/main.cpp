// obs_track: observability-aware range-only tracking, as a batch command-line simulator.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "commands.hpp"

namespace {

bool is_subcommand(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == name) return true;
  return false;
}

// Every command's last step: what it printed must have reached standard output. A full pipe or
// device (`> /dev/full`), or a closed descriptor, is exit 1 with a line on stderr, whatever the
// command, instead of a success whose report was lost.
int finish(int code) {
  std::cout.flush();
  errno = 0;
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout.good();
  if (failed) {
    const int error = errno;
    std::fprintf(stderr, "obs_track: cannot write standard output: %s\n",
                 error ? std::strerror(error) : "the device is full, or the descriptor closed");
    return obs_track::cli::kExitFailure;
  }
  return code;
}

int dispatch(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) { return finish(dispatch(argc, argv)); }

namespace {

int dispatch(int argc, char** argv) {
  using namespace obs_track::cli;
  CLI::App app{"obs_track: range-only target tracking with an observability barrier (CBF)"};
  app.set_version_flag("--version", std::string("obs_track ") + OBS_TRACK_VERSION);
  app.require_subcommand(1);

  std::map<const CLI::App*, Action> actions;
  auto add = [&](Action (*adder)(CLI::App&), const char* name) {
    Action a = adder(app);
    actions[app.get_subcommand(name)] = std::move(a);
  };
  add(add_run_command, "run");
  add(add_validate_command, "validate");
  add(add_table_command, "table");
  add(add_bench_command, "bench");
  add(add_sweep_command, "sweep");
  add(add_collect_command, "collect");
  add(add_keys_command, "keys");
  add(add_calibrate_command, "calibrate");

  // CLI11 reports an unknown subcommand only as "a subcommand is required": name it instead.
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(app, argv[1])) {
    std::cerr << "obs_track: unknown command '" << argv[1] << "' (expected one of: run, validate, table, bench, sweep, collect, keys, calibrate)\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "obs_track: " << e.what() << " (see obs_track --help)\n";
    return kExitBadInput;
  }
  for (const auto& [sub, action] : actions) {
    if (sub->parsed()) return action();
  }
  return kExitBadInput;
}

}  // namespace
