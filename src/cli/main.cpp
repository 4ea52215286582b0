// obs_track: observability-aware range-only tracking, as a batch command-line simulator.

#include <iostream>
#include <map>

#include "commands.hpp"

int main(int argc, char** argv) {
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
