// obs_track validate FILE... : checks only, every problem of every file at once.

#include <iostream>

#include "commands.hpp"
#include "obs_track/io/scenario_loader.hpp"

namespace obs_track::cli {

Action add_validate_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  auto force = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("validate", "Check scenario files without running them");
  cmd->add_option("files", *files, "Scenario YAML files")->required();
  add_set_option(*cmd, *overrides);
  add_force_option(*cmd, *force);
  return [files, overrides, force] {
    int bad = 0;
    for (const std::string& f : *files) {
      const std::vector<std::string> errors = io::validate_scenario(f, *overrides, limit_policy(*force));
      if (errors.empty()) {
        std::cout << f << ": ok\n";
        continue;
      }
      ++bad;
      for (const std::string& e : errors) std::cerr << e << '\n';
    }
    return bad == 0 ? kExitOk : kExitBadInput;
  };
}

}  // namespace obs_track::cli
