#include "obs_track/io/scenario_schema.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace obs_track::io {
namespace {

// The values each enum key accepts; their spellings are the to_string names (scenario.cpp).
constexpr std::array kVehicleKinds{VehicleKind::unicycle};
constexpr std::array kTargetKinds{TargetKind::figure8};
constexpr std::array kNominalKinds{NominalKind::one_step_mpc};
constexpr std::array kFilterKinds{FilterKind::none, FilterKind::cbf};
constexpr std::array kFeedbackKinds{FeedbackKind::state, FeedbackKind::output};
constexpr std::array kIntegratorMethods{IntegratorMethod::adams, IntegratorMethod::bdf};

std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// Reads `key` as a section with `read`, then reports its unknown keys. A section that is not a
// map has been reported by section() and is skipped.
template <class Read>
void read_section(MapReader& parent, std::string_view key, Read read) {
  if (std::optional<MapReader> section = parent.section(key)) {
    read(*section);
    section->finish();
  }
}

// False when the file is written for another schema version: its keys may then mean
// something else, and checking them against this schema would only bury the real problem.
bool read_schema_version(MapReader& root, Scenario& scenario) {
  if (!root.has("schema_version")) {
    root.report("schema_version", "schema_version: missing (a scenario file must say 'schema_version: 1')");
    return true;
  }
  int version = kScenarioSchemaVersion;
  root.integer("schema_version", version, std::numeric_limits<int>::min());
  if (version != kScenarioSchemaVersion) {
    root.report_expected("schema_version", std::to_string(kScenarioSchemaVersion) +
                                               " (the only schema version this obs_track reads)");
    return false;
  }
  scenario.schema_version = version;
  return true;
}

// --- vehicle: `type` picks the model, and the model's own keys sit beside it. A new vehicle
// adds its enum value, a read_<vehicle> function and a case below.

void read_unicycle(MapReader& vehicle, UnicycleParams& params) {
  vehicle.real("speed_max", params.speed_max, Range::positive);
  vehicle.real("turn_rate_max", params.turn_rate_max, Range::positive);
  vehicle.real("accel_max", params.accel_max, Range::positive);
}

void read_vehicle(MapReader& vehicle, Scenario& scenario) {
  if (!vehicle.choice("type", scenario.vehicle, kVehicleKinds)) {
    vehicle.accept_all_keys();  // without a valid type, no key beside it can be judged
    return;
  }
  switch (scenario.vehicle) {
    case VehicleKind::unicycle: read_unicycle(vehicle, scenario.unicycle); break;
  }
}

// The vehicle's speed limit, which bounds the initial speed.
double speed_limit(const Scenario& scenario) {
  switch (scenario.vehicle) {
    case VehicleKind::unicycle: return scenario.unicycle.speed_max;
  }
  return std::numeric_limits<double>::infinity();
}

// --- target: the same pattern as the vehicle.

void read_figure8(MapReader& target, Figure8Params& params) {
  target.real("amplitude_x", params.amplitude_x, Range::non_negative);
  target.real("amplitude_y", params.amplitude_y, Range::non_negative);
  target.real("period", params.period, Range::positive);
  std::array<double, 2> center{params.center_x, params.center_y};
  target.reals("center", center);
  params.center_x = center[0];
  params.center_y = center[1];
}

void read_target(MapReader& target, Scenario& scenario) {
  if (!target.choice("type", scenario.target, kTargetKinds)) {
    target.accept_all_keys();
    return;
  }
  switch (scenario.target) {
    case TargetKind::figure8: read_figure8(target, scenario.figure8); break;
  }
}

void read_initial(MapReader& initial, Scenario& scenario) {
  InitialConditions& params = scenario.initial;
  initial.reals("relative_position", params.relative_position);
  initial.real("heading", params.heading);
  initial.real("speed", params.speed);
  initial.reals("estimate_offset", params.estimate_offset);
  const double limit = speed_limit(scenario);
  if (std::abs(params.speed) > limit) {
    initial.report_expected("speed", "a speed within +-vehicle.speed_max = " + short_number(limit));
  }
}

void read_noise(MapReader& noise, NoiseParams& params) {
  noise.integer("seed", params.seed, std::uint64_t{0});
  noise.real("range_std", params.range_std, Range::non_negative);
  noise.real("heading_std", params.heading_std, Range::non_negative);
  noise.real("speed_std", params.speed_std, Range::non_negative);
}

// Without ekf.measurement_std the EKF assumes the true noise levels. A true level of 0 is a
// fine simulation choice, but a zero measurement std would make the EKF's R singular, so
// then the user must choose the EKF's value.
void default_measurement_std(MapReader& noise, Scenario& scenario) {
  const NoiseParams& truth = scenario.noise;
  scenario.ekf.measurement_std = {truth.range_std, truth.heading_std, truth.speed_std};
  const std::array<const char*, 3> keys{"range_std", "heading_std", "speed_std"};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (scenario.ekf.measurement_std[i] != 0.0) continue;
    noise.report(keys[i], std::string("ekf.measurement_std: must be given when noise.") + keys[i] +
                              " is 0 (it defaults to the noise stds, and a zero std makes the EKF's R singular)");
  }
}

void read_ekf(MapReader& ekf, EkfParams& params) {
  ekf.reals("process_std", params.process_std, Range::non_negative);
  ekf.reals("initial_std", params.initial_std, Range::positive);
  ekf.reals("measurement_std", params.measurement_std, Range::positive);
}

// noise before ekf, whatever their order in the file: the EKF's default depends on the noise.
void read_noise_and_ekf(MapReader& root, Scenario& scenario) {
  std::optional<MapReader> noise = root.section("noise");
  if (noise) read_noise(*noise, scenario.noise);
  std::optional<MapReader> ekf = root.section("ekf");
  if (ekf) read_ekf(*ekf, scenario.ekf);
  if (noise && ekf && !ekf->has("measurement_std")) default_measurement_std(*noise, scenario);
  if (noise) noise->finish();
  if (ekf) ekf->finish();
}

void read_one_step_mpc(MapReader& mpc, OneStepMpcParams& params) {
  mpc.integer("turn_rate_grid", params.turn_rate_grid, 3);
  mpc.real("turn_rate_tolerance", params.turn_rate_tolerance, Range::positive);
}

void read_controller(MapReader& controller, Scenario& scenario) {
  controller.choice("nominal", scenario.nominal, kNominalKinds);
  read_section(controller, "one_step_mpc", [&](MapReader& mpc) { read_one_step_mpc(mpc, scenario.one_step_mpc); });
}

void read_filter(MapReader& filter, Scenario& scenario) {
  filter.choice("type", scenario.filter, kFilterKinds);
  filter.real("gamma", scenario.cbf.gamma, Range::positive);
}

// The run samples at t = 0, dt, ..., duration, so duration must be a whole number of steps.
void check_whole_steps(MapReader& simulation, const SimulationParams& params) {
  const double steps = params.duration / params.dt;
  const double whole = std::round(steps);
  if (whole >= 1.0 && std::abs(params.duration - whole * params.dt) <= 1e-9 * params.duration) return;
  const std::string count = " (" + short_number(steps) + " steps)";
  if (simulation.has("duration")) {
    simulation.report_expected("duration", "a whole multiple of simulation.dt = " + short_number(params.dt) + count);
  } else {
    simulation.report_expected("dt", "a divisor of simulation.duration = " + short_number(params.duration) + count);
  }
}

void read_simulation(MapReader& simulation, SimulationParams& params) {
  simulation.real("duration", params.duration, Range::positive);
  simulation.real("dt", params.dt, Range::positive);
  check_whole_steps(simulation, params);
}

void read_integrator(MapReader& integrator, IntegratorParams& params) {
  integrator.choice("method", params.method, kIntegratorMethods);
  integrator.real("rtol", params.rtol, Range::positive);
  integrator.real("atol", params.atol, Range::positive);
  integrator.integer("max_steps", params.max_steps, 1L);
}

}  // namespace

void read_scenario(MapReader& root, Scenario& scenario) {
  if (!read_schema_version(root, scenario)) {
    root.accept_all_keys();
    return;
  }
  root.text("name", scenario.name);
  read_section(root, "vehicle", [&](MapReader& vehicle) { read_vehicle(vehicle, scenario); });
  read_section(root, "target", [&](MapReader& target) { read_target(target, scenario); });
  read_section(root, "initial", [&](MapReader& initial) { read_initial(initial, scenario); });
  read_noise_and_ekf(root, scenario);
  read_section(root, "controller", [&](MapReader& controller) { read_controller(controller, scenario); });
  read_section(root, "filter", [&](MapReader& filter) { read_filter(filter, scenario); });
  root.choice("feedback", scenario.feedback, kFeedbackKinds);
  read_section(root, "simulation", [&](MapReader& simulation) { read_simulation(simulation, scenario.simulation); });
  read_section(root, "integrator", [&](MapReader& integrator) { read_integrator(integrator, scenario.integrator); });
}

}  // namespace obs_track::io
