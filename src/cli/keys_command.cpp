// obs_track keys: the scenario keys that parts declare once (today the target paths), one per
// line, tab-separated: section, key, default, unit, range, meaning. scripts/gen-reference.py
// builds docs/reference/scenario-keys.md's target tables from it.

#include <iostream>

#include "commands.hpp"
#include "obs_track/io/declared_keys.hpp"

namespace obs_track::cli {

Action add_keys_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "keys", "List the scenario keys that parts declare (the target paths): section, key, default, unit, range, meaning");
  (void)cmd;
  return [] {
    std::cout << "section\tkey\tdefault\tunit\trange\tmeaning\n";
    for (const io::DeclaredKey& k : io::declared_keys()) {
      std::cout << k.section << '\t' << k.key << '\t' << k.default_text << '\t' << k.unit << '\t' << k.range << '\t'
                << k.meaning << '\n';
    }
    return kExitOk;
  };
}

}  // namespace obs_track::cli
