// obs_track keys: every scenario key, as declared once beside its part, one per line,
// tab-separated: vehicle, section, key, default, unit, range, meaning (sections too, with range
// "section"). scripts/gen-reference.py builds docs/reference/scenario-keys.md from it. With
// --config VEHICLE: that vehicle's commented defaults, configs/VEHICLE.yaml.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "obs_track/io/declared_keys.hpp"

namespace obs_track::cli {

Action add_keys_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "keys", "List every scenario key: vehicle, section, key, default, unit, range, meaning (tab-separated)");
  auto config = std::make_shared<std::string>();
  std::vector<std::string> vehicles;
  for (VehicleKind vehicle : kVehicleKinds) vehicles.emplace_back(to_string(vehicle));
  cmd->add_option("--config", *config, "Print the commented defaults of this vehicle instead (configs/VEHICLE.yaml)")
      ->check(CLI::IsMember(vehicles));
  return [config] {
    if (!config->empty()) {
      for (VehicleKind vehicle : kVehicleKinds)
        if (*config == to_string(vehicle)) std::cout << io::default_config(vehicle);
      return kExitOk;
    }
    std::cout << "vehicle\tsection\tkey\tdefault\tunit\trange\tmeaning\n";
    for (const io::DeclaredKey& k : io::declared_keys()) {
      std::cout << k.vehicle << '\t' << k.section << '\t' << k.key << '\t' << k.default_text << '\t' << k.unit << '\t'
                << k.range << '\t' << k.meaning << '\n';
    }
    return kExitOk;
  };
}

}  // namespace obs_track::cli
