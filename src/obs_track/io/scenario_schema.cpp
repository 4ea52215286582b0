#include "obs_track/io/scenario_schema.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <filesystem>
#include <memory>

#include "obs_track/io/key_reader.hpp"

namespace obs_track::io {
namespace {

// The values each enum key accepts; their spellings are the to_string names (scenario.cpp).
constexpr std::array kVehicleKinds{VehicleKind::unicycle, VehicleKind::glider};
constexpr std::array kNominalKinds{NominalKind::one_step_mpc, NominalKind::backstepping,
                                   NominalKind::observability_mpc};
constexpr std::array kFilterKinds{FilterKind::none, FilterKind::cbf};
constexpr std::array kFeedbackKinds{FeedbackKind::state, FeedbackKind::output};
constexpr std::array kIntegratorMethods{IntegratorMethod::adams, IntegratorMethod::bdf};
constexpr std::array kObservabilityMetrics{ObservabilityMetric::barrier, ObservabilityMetric::inverse_condition};
constexpr std::array kDepthReferences{DepthReference::current, DepthReference::triangle};
constexpr std::array kDetOpInputs{DetOpInput::acceleration, DetOpInput::turn_rate};
constexpr std::array kInputWeightings{InputWeighting::unit, InputWeighting::box};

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

// A check spanning several keys: unless `ok`, reports `key`, whose value is `value`, as
// "PATH: expected EXPECTATION, got 'TEXT'", or "got the default VALUE" when the file leaves it
// out (and a limit given elsewhere excludes its default).
void check(MapReader& map, std::string_view key, double value, bool ok, const std::string& expectation) {
  if (ok) return;
  if (map.has(key)) return map.report_expected(key, expectation);
  map.report(key, map.path_of(key) + ": expected " + expectation + ", got the default " + short_number(value));
}

// Unless --force lifted the limits, reports `key` when `amount` (what it asks for, described by
// `what`) exceeds `limit` of scenario_limits.hpp, saying the limit, why it exists and how to lift it.
void check_limit(MapReader& map, std::string_view key, double amount, double limit, const std::string& what,
                 const std::string& why) {
  if (!map.limits_enforced() || amount <= limit) return;
  map.report(key, map.path_of(key) + ": " + what + " is above the limit of " + short_number(limit) + " (" + why +
                      "); pass --force to lift the limits");
}

// Tolerances and perturbations below what double precision resolves (a relative 2.2e-16):
// a search for them never meets its test, or a difference of two values that equal each other
// in doubles is 0 (a NaN score). `minimum` and `why` say what the numerics can do.
void check_resolvable(MapReader& map, std::string_view key, double value, double minimum, const std::string& why) {
  if (!map.has(key) || value >= minimum) return;
  map.report_expected(key, "a value of at least " + short_number(minimum) + " (" + why + ")");
}

// "a speed within +-vehicle.speed_max = 0.3".
std::string within_limit(std::string_view what, std::string_view limit_key, double limit) {
  return std::string(what) + " within +-vehicle." + std::string(limit_key) + " = " + short_number(limit);
}

// --- sections whose keys depend on the vehicle. Each is read by a SectionReader that switches
// on scenario.vehicle: a new vehicle adds its enum value and a case to each of them.

using SectionReader = void (*)(MapReader&, Scenario&);

std::string vehicle_setting(VehicleKind vehicle) { return std::string("vehicle.type ") + to_string(vehicle); }

// The keys `read` declares for a scenario of `vehicle`: a dry run over an empty map.
std::vector<std::string> keys_read(SectionReader read, VehicleKind vehicle) {
  Diagnostics ignored("");
  MapReader empty(ignored, YAML::Node(), "", YAML::Mark::null_mark());
  Scenario scratch = default_scenario(vehicle);
  read(empty, scratch);
  return empty.known_keys();
}

// Tells `section` that its keys depend on the vehicle type, so that an unknown key says which
// vehicle it was judged for, and a key of another vehicle says that it is one.
void depend_on_vehicle(MapReader& section, VehicleKind vehicle, SectionReader read) {
  std::vector<MapReader::KeysUnder> others;
  for (VehicleKind other : kVehicleKinds)
    if (other != vehicle) others.push_back({vehicle_setting(other), keys_read(read, other)});
  section.keys_depend_on(vehicle_setting(vehicle), std::move(others));
}

// Reads the section `key` with `read`; the caller finishes it. nullopt when it is not a map.
std::optional<MapReader> open_vehicle_section(MapReader& parent, std::string_view key, Scenario& scenario,
                                              SectionReader read) {
  std::optional<MapReader> section = parent.section(key);
  if (section) {
    depend_on_vehicle(*section, scenario.vehicle, read);
    read(*section, scenario);
  }
  return section;
}

void read_vehicle_section(MapReader& parent, std::string_view key, Scenario& scenario, SectionReader read) {
  if (std::optional<MapReader> section = open_vehicle_section(parent, key, scenario, read)) section->finish();
}

// --- vehicle: `type` picks the model, and the model's own keys sit beside it.

void read_unicycle(MapReader& vehicle, UnicycleParams& params) {
  vehicle.real("speed_max", params.speed_max, Range::positive);
  vehicle.real("turn_rate_max", params.turn_rate_max, Range::positive);
  vehicle.real("accel_max", params.accel_max, Range::positive);
}

// Hydrodynamic coefficients (docs/model/glider.md, "Hydrodynamics"): signs vary, so any finite value.
void read_glider_coefficients(MapReader& vehicle, GliderParams& params) {
  vehicle.real("cd0", params.cd0);
  vehicle.real("cd_alpha", params.cd_alpha);
  vehicle.real("cd_delta", params.cd_delta);
  vehicle.real("cfs_beta", params.cfs_beta);
  vehicle.real("cfs_delta", params.cfs_delta);
  vehicle.real("cl0", params.cl0);
  vehicle.real("cl_alpha", params.cl_alpha);
  vehicle.boolean("lift_cos_alpha", params.lift_cos_alpha);
  vehicle.real("cm0", params.cm0);
  vehicle.real("cmp_alpha", params.cmp_alpha);
  vehicle.real("cmr_beta", params.cmr_beta);
  vehicle.real("cmy_beta", params.cmy_beta);
  vehicle.real("cmy_delta", params.cmy_delta);
  vehicle.reals("kq", params.kq);
}

// Optional actuator dynamics (docs/model/glider.md, "Inputs and actuators"): x_a' = sat_{+-rate}(gain (c - x_a)).
void read_glider_actuators(MapReader& actuators, GliderParams::GliderActuators& params) {
  actuators.boolean("slew_limits", params.slew_limits);
  actuators.real("pump_rate", params.pump_rate, Range::positive);
  actuators.real("mass_rate", params.mass_rate, Range::positive);
  actuators.real("tail_rate", params.tail_rate, Range::positive);
  actuators.real("gain", params.gain, Range::positive);
}

void read_glider(MapReader& vehicle, GliderParams& params) {
  vehicle.real("g", params.g, Range::positive);
  vehicle.real("rho", params.rho, Range::positive);
  vehicle.reals("mass", params.mass, Range::positive);
  vehicle.real("movable_mass", params.movable_mass, Range::positive);
  vehicle.real("offset_mass", params.offset_mass, Range::positive);
  vehicle.real("offset_mass_z", params.offset_mass_z);
  vehicle.reals("inertia", params.inertia, Range::positive);
  vehicle.reals("rate_damping", params.rate_damping, Range::non_negative);
  vehicle.real("area", params.area, Range::positive);
  read_glider_coefficients(vehicle, params);
  vehicle.real("m0_max", params.m0_max, Range::positive);
  vehicle.real("rp1_max", params.rp1_max, Range::positive);
  vehicle.real("delta_max", params.delta_max, Range::positive);
  read_section(vehicle, "actuators", [&](MapReader& a) { read_glider_actuators(a, params.actuators); });
}

void read_vehicle_params(MapReader& vehicle, Scenario& scenario) {
  switch (scenario.vehicle) {
    case VehicleKind::unicycle: read_unicycle(vehicle, scenario.unicycle); break;
    case VehicleKind::glider: read_glider(vehicle, scenario.glider); break;
  }
}

// The defaults of every other section depend on the vehicle: start again from its defaults,
// keeping the name and where the scenario came from.
void start_from_defaults(Scenario& scenario, VehicleKind vehicle) {
  Scenario fresh = default_scenario(vehicle);
  fresh.name = std::move(scenario.name);
  fresh.source_path = std::move(scenario.source_path);
  scenario = std::move(fresh);
}

// Read before every other section, which all depend on the type. False when the type is not
// known (after reporting): then the rest cannot be judged.
bool read_vehicle(MapReader& root, Scenario& scenario) {
  std::optional<MapReader> vehicle = root.section("vehicle");
  if (!vehicle) return false;
  VehicleKind type = VehicleKind::unicycle;
  const bool known = vehicle->choice("type", type, kVehicleKinds);
  if (known) {
    start_from_defaults(scenario, type);
    depend_on_vehicle(*vehicle, type, read_vehicle_params);
    read_vehicle_params(*vehicle, scenario);
  } else {
    vehicle->accept_all_keys();
  }
  vehicle->finish();
  return known;
}

// --- target: `type` picks the path, and the path's own keys (declared once beside it, in
// targets/) sit beside it.

// The directory a scenario's relative paths are resolved against: the scenario file's.
std::filesystem::path scenario_directory(const Scenario& scenario) {
  return std::filesystem::path(scenario.source_path).parent_path();
}

// A recorded track's file is read with the scenario, so that `validate` judges it too.
void load_recorded_track(MapReader& target, Scenario& scenario) {
  RecordedTrackParams& p = scenario.target.recorded;
  if (p.file.empty()) {
    target.report("file", target.path_of("file") + ": missing (a recorded target needs its track file, a CSV of t,x,y[,z])");
    return;
  }
  const std::filesystem::path file(p.file);
  p.resolved = (file.is_absolute() ? file : scenario_directory(scenario) / file).lexically_normal().string();
  auto track = std::make_shared<TrackData>();
  if (const std::optional<TrackProblem> problem = load_track(p.resolved, *track)) {
    const std::string where = problem->line ? p.resolved + ":" + std::to_string(problem->line) : p.resolved;
    target.report("file", target.path_of("file") + ": " + where + ": " + problem->message);
    return;
  }
  p.track = std::move(track);
}

void read_target(MapReader& target, Scenario& scenario) {
  if (!target.choice("type", scenario.target.type, kTargetKinds)) {
    target.accept_all_keys();
    return;
  }
  KeyReader keys{target};
  declare_target_keys(keys, scenario.target);
  switch (scenario.target.type) {
    case TargetKind::figure8:
    case TargetKind::circle:
    case TargetKind::line: break;
    case TargetKind::waypoints:
      if (const std::string problem = waypoints_problem(scenario.target.waypoints); !problem.empty()) {
        target.report_expected("points", "waypoints making a path (" + problem + ")");
      }
      break;
    case TargetKind::recorded: load_recorded_track(target, scenario); break;
  }
}

// A recorded track must cover the run: from t <= 0 to t >= simulation.duration.
void check_track_covers_run(MapReader& root, const Scenario& scenario) {
  const RecordedTrackParams& p = scenario.target.recorded;
  if (scenario.target.type != TargetKind::recorded || !p.track) return;
  const double first = p.track->t.front(), last = p.track->t.back();
  const double duration = scenario.simulation.duration;
  if (first <= 0.0 && last >= duration) return;
  std::optional<MapReader> target = root.section("target");
  if (!target) return;
  target->report("file", target->path_of("file") + ": " + p.resolved + ": the track covers t = " + short_number(first) +
                             " to " + short_number(last) + " s, the run t = 0 to " + short_number(duration) +
                             " s (simulation.duration)");
}

// --- initial: the horizontal start is shared; the rest of the state is the vehicle's.

void read_unicycle_start(MapReader& initial, Scenario& scenario) {
  double& speed = scenario.initial.speed;
  const double limit = scenario.unicycle.speed_max;
  initial.real("speed", speed);
  check(initial, "speed", speed, std::abs(speed) <= limit, within_limit("a speed", "speed_max", limit));
}

// The glider starts in the steady glide of its trim inputs, which must lie in the input box
// (and a zero net buoyancy gives no glide at all).
void read_glider_start(MapReader& initial, Scenario& scenario) {
  GliderInitial& start = scenario.glider_initial;
  const GliderParams& box = scenario.glider;
  initial.real("depth", start.depth, Range::non_negative);
  initial.real("trim_m0", start.trim_m0);
  initial.real("trim_rp1", start.trim_rp1);
  check(initial, "trim_m0", start.trim_m0, start.trim_m0 != 0.0 && std::abs(start.trim_m0) <= box.m0_max,
        within_limit("a nonzero net buoyancy", "m0_max", box.m0_max));
  check(initial, "trim_rp1", start.trim_rp1, std::abs(start.trim_rp1) <= box.rp1_max,
        within_limit("a mass position", "rp1_max", box.rp1_max));
}

void read_initial(MapReader& initial, Scenario& scenario) {
  InitialConditions& params = scenario.initial;
  initial.reals("relative_position", params.relative_position);
  initial.real("heading", params.heading);
  switch (scenario.vehicle) {
    case VehicleKind::unicycle: read_unicycle_start(initial, scenario); break;
    case VehicleKind::glider: read_glider_start(initial, scenario); break;
  }
  initial.reals("estimate_offset", params.estimate_offset);
}

// --- noise and ekf: the seed is shared; the measurements are the vehicle's.

void read_unicycle_noise(MapReader& noise, NoiseParams& params) {
  noise.real("range_std", params.range_std, Range::non_negative);
  noise.real("heading_std", params.heading_std, Range::non_negative);
  noise.real("speed_std", params.speed_std, Range::non_negative);
}

void read_glider_noise(MapReader& noise, GliderNoiseParams& params) {
  noise.real("range_std", params.range_std, Range::non_negative);
  noise.real("depth_std", params.depth_std, Range::non_negative);
  noise.real("attitude_std", params.attitude_std, Range::non_negative);
  noise.real("velocity_std", params.velocity_std, Range::non_negative);
  noise.real("rate_std", params.rate_std, Range::non_negative);
}

void read_noise(MapReader& noise, Scenario& scenario) {
  noise.integer("seed", scenario.noise.seed, std::uint64_t{0});
  switch (scenario.vehicle) {
    case VehicleKind::unicycle: read_unicycle_noise(noise, scenario.noise); break;
    case VehicleKind::glider: read_glider_noise(noise, scenario.glider_noise); break;
  }
}

void read_unicycle_ekf(MapReader& ekf, EkfParams& params) {
  ekf.reals("process_std", params.process_std, Range::non_negative);
  ekf.reals("initial_std", params.initial_std, Range::positive);
  ekf.reals("measurement_std", params.measurement_std, Range::positive);
}

void read_glider_ekf(MapReader& ekf, GliderEkfParams& params) {
  ekf.real("process_std", params.process_std, Range::non_negative);
  ekf.real("initial_std", params.initial_std, Range::positive);
  ekf.real("range_std", params.range_std, Range::positive);
}

void read_ekf(MapReader& ekf, Scenario& scenario) {
  switch (scenario.vehicle) {
    case VehicleKind::unicycle: read_unicycle_ekf(ekf, scenario.ekf); break;
    case VehicleKind::glider: read_glider_ekf(ekf, scenario.glider_ekf); break;
  }
}

// An EKF measurement std left out assumes the true noise level `truth` of noise.`noise_key`
// (`source` says so in the message). A true level of 0 is a fine simulation choice, but a zero
// measurement std would make the EKF's R singular, so then the user must choose the EKF's value.
void default_from_noise(MapReader& noise, std::string_view noise_key, double truth, double& measurement_std,
                        std::string_view ekf_key, std::string_view source) {
  measurement_std = truth;
  if (truth != 0.0) return;
  noise.report(noise_key, "ekf." + std::string(ekf_key) + ": must be given when noise." + std::string(noise_key) +
                              " is 0 (it defaults to " + std::string(source) +
                              ", and a zero std makes the EKF's R singular)");
}

void default_unicycle_measurement_std(MapReader& noise, Scenario& scenario) {
  const NoiseParams& truth = scenario.noise;
  const std::array<std::string_view, 3> keys{"range_std", "heading_std", "speed_std"};
  const std::array<double, 3> levels{truth.range_std, truth.heading_std, truth.speed_std};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    default_from_noise(noise, keys[i], levels[i], scenario.ekf.measurement_std[i], "measurement_std", "the noise stds");
  }
}

void default_ekf_from_noise(MapReader& noise, MapReader& ekf, Scenario& scenario) {
  switch (scenario.vehicle) {
    case VehicleKind::unicycle:
      if (!ekf.has("measurement_std")) default_unicycle_measurement_std(noise, scenario);
      break;
    case VehicleKind::glider:
      if (!ekf.has("range_std")) {
        default_from_noise(noise, "range_std", scenario.glider_noise.range_std, scenario.glider_ekf.range_std,
                           "range_std", "noise.range_std");
      }
      break;
  }
}

// noise before ekf, whatever their order in the file: the EKF's default depends on the noise.
void read_noise_and_ekf(MapReader& root, Scenario& scenario) {
  std::optional<MapReader> noise = open_vehicle_section(root, "noise", scenario, read_noise);
  std::optional<MapReader> ekf = open_vehicle_section(root, "ekf", scenario, read_ekf);
  if (noise && ekf) default_ekf_from_noise(*noise, *ekf, scenario);
  if (noise) noise->finish();
  if (ekf) ekf->finish();
}

// --- controller: each vehicle has its own nominal controller, with its own section.

void read_one_step_mpc(MapReader& mpc, OneStepMpcParams& params) {
  mpc.integer("turn_rate_grid", params.turn_rate_grid, 3);
  check_limit(mpc, "turn_rate_grid", params.turn_rate_grid, limits::kMaxTurnRateGrid,
              std::to_string(params.turn_rate_grid) + " grid points", "each is evaluated at every sample");
  mpc.real("turn_rate_tolerance", params.turn_rate_tolerance, Range::positive);
  check_resolvable(mpc, "turn_rate_tolerance", params.turn_rate_tolerance, 1e-12,
                   "rad/s: the golden-section bracket cannot shrink below the spacing of doubles near the turn rates");
}

// The paper's Eq. 23 MPC. The glider's prediction integrates its model over the horizon:
// `prediction_step` exists only there (the unicycle's step is exact).
void read_observability_mpc(MapReader& mpc, ObservabilityMpcParams& params, VehicleKind vehicle) {
  mpc.integer("horizon", params.horizon, 1);
  check_limit(mpc, "horizon", params.horizon, limits::kMaxObservabilityHorizon,
              "a horizon of " + std::to_string(params.horizon) + " steps",
              "an SLSQP problem in N (glider) or 2 N (unicycle) inputs is solved at every sample");
  mpc.real("beta", params.beta, Range::unit_interval);
  mpc.choice("metric", params.metric, kObservabilityMetrics);
  mpc.integer("max_evaluations", params.max_evaluations, 1);
  check_limit(mpc, "max_evaluations", params.max_evaluations, limits::kMaxOptimizerEvaluations,
              std::to_string(params.max_evaluations) + " evaluations", "per sample");
  mpc.real("tolerance", params.tolerance, Range::positive);
  check_resolvable(mpc, "tolerance", params.tolerance, 1e-15,
                   "relative: below double precision SLSQP cannot meet it and runs to max_evaluations");
  if (vehicle == VehicleKind::glider) {
    mpc.real("prediction_step", params.prediction_step, Range::positive);
    check_limit(mpc, "prediction_step", 1.0 / params.prediction_step, limits::kMaxPredictionStepsPerSecond,
                short_number(1.0 / params.prediction_step) + " RK4 steps per second",
                "the glider's prediction runs about 20 times per sample over the whole horizon");
  }
}

// The pitch reference switches sign at depth_top going up and at depth_bottom going down.
void check_depth_band(MapReader& backstepping, const BacksteppingParams& params) {
  const bool ok = params.depth_top < params.depth_bottom;
  if (backstepping.has("depth_bottom")) {
    check(backstepping, "depth_bottom", params.depth_bottom, ok,
          "a depth > " + backstepping.path_of("depth_top") + " = " + short_number(params.depth_top));
  } else {
    check(backstepping, "depth_top", params.depth_top, ok,
          "a depth < " + backstepping.path_of("depth_bottom") + " = " + short_number(params.depth_bottom));
  }
}

void read_backstepping(MapReader& backstepping, BacksteppingParams& params) {
  backstepping.real("k_o", params.k_o, Range::positive);
  backstepping.real("c", params.c, Range::non_negative);
  backstepping.real("k_z", params.k_z, Range::positive);
  backstepping.real("k_1", params.k_1, Range::positive);
  backstepping.real("k_xi", params.k_xi, Range::positive);
  backstepping.real("k_3", params.k_3, Range::positive);
  backstepping.real("k_eta", params.k_eta, Range::positive);
  backstepping.real("lookahead", params.lookahead, Range::positive);
  backstepping.real("turn_gain", params.turn_gain, Range::positive);
  backstepping.real("pitch_ref", params.pitch_ref, Range::positive);
  backstepping.real("depth_top", params.depth_top, Range::positive);
  backstepping.real("depth_bottom", params.depth_bottom, Range::positive);
  backstepping.real("depth_rate", params.depth_rate, Range::positive);
  backstepping.choice("depth_reference", params.depth_reference, kDepthReferences);
  check_depth_band(backstepping, params);
}

bool drives(NominalKind nominal, VehicleKind vehicle) {
  switch (nominal) {
    case NominalKind::one_step_mpc: return vehicle == VehicleKind::unicycle;
    case NominalKind::observability_mpc: return true;
    case NominalKind::backstepping: return vehicle == VehicleKind::glider;
  }
  return false;
}

// "'backstepping'": the nominal controllers of `vehicle`, as a choice() message lists them.
std::string nominal_names(VehicleKind vehicle) {
  std::string names;
  for (NominalKind nominal : kNominalKinds)
    if (drives(nominal, vehicle)) names += (names.empty() ? "'" : ", '") + std::string(to_string(nominal)) + "'";
  return names;
}

void read_controller(MapReader& controller, Scenario& scenario) {
  if (controller.choice("nominal", scenario.nominal, kNominalKinds) && !drives(scenario.nominal, scenario.vehicle)) {
    controller.report_expected("nominal", "a nominal controller of " + vehicle_setting(scenario.vehicle) + " (" +
                                              nominal_names(scenario.vehicle) + ")");
  }
  switch (scenario.vehicle) {
    case VehicleKind::unicycle:
      // Both sections are valid whichever of the two `nominal` picks.
      read_section(controller, "one_step_mpc", [&](MapReader& mpc) { read_one_step_mpc(mpc, scenario.one_step_mpc); });
      read_section(controller, "observability_mpc", [&](MapReader& mpc) {
        read_observability_mpc(mpc, scenario.observability_mpc, VehicleKind::unicycle);
      });
      break;
    case VehicleKind::glider:
      // The glider's observability MPC keeps the backstepping's depth and pitch channels, so
      // both sections are valid whichever `nominal` picks.
      read_section(controller, "backstepping", [&](MapReader& b) { read_backstepping(b, scenario.backstepping); });
      read_section(controller, "observability_mpc", [&](MapReader& mpc) {
        read_observability_mpc(mpc, scenario.observability_mpc, VehicleKind::glider);
      });
      break;
  }
}

// --- filter.barriers: one section per barrier kind, each with `enabled` and its own keys.

template <class Params>
void read_softness(MapReader& barrier, Params& params) {
  barrier.boolean("soft", params.soft);
  barrier.real("penalty", params.penalty, Range::positive);
}

// det_op.input exists only for the glider (the unicycle's turn rate is its input already).
void read_barriers(MapReader& barriers, BarrierParams& params, VehicleKind vehicle) {
  read_section(barriers, "det_op", [&](MapReader& b) {
    b.boolean("enabled", params.det_op.enabled);
    b.real("margin", params.det_op.margin, Range::non_negative);
    read_softness(b, params.det_op);
    if (vehicle == VehicleKind::glider) b.choice("input", params.det_op.input, kDetOpInputs);
  });
  read_section(barriers, "inverse_condition", [&](MapReader& b) {
    b.boolean("enabled", params.inverse_condition.enabled);
    b.real("threshold", params.inverse_condition.threshold, Range::unit_interval);
    check(b, "threshold", params.inverse_condition.threshold, params.inverse_condition.threshold < 1.0,
          "a number in [0, 1) (sigma_min / sigma_max is at most 1)");
    read_softness(b, params.inverse_condition);
  });
  read_section(barriers, "covariance", [&](MapReader& b) {
    b.boolean("enabled", params.covariance.enabled);
    b.real("trace_max", params.covariance.trace_max, Range::positive);
    b.real("rate", params.covariance.rate, Range::positive);
    read_softness(b, params.covariance);
  });
  read_section(barriers, "min_range", [&](MapReader& b) {
    b.boolean("enabled", params.min_range.enabled);
    b.real("distance", params.min_range.distance, Range::positive);
    b.real("buffer", params.min_range.buffer, Range::non_negative);
    b.real("estimate_sigmas", params.min_range.estimate_sigmas, Range::non_negative);
    b.real("rate", params.min_range.rate, Range::positive);
    read_softness(b, params.min_range);
  });
}

bool any_barrier(const BarrierParams& b) {
  return b.det_op.enabled || b.inverse_condition.enabled || b.covariance.enabled || b.min_range.enabled;
}

// filter.solver: the CBF filter core's tunables (control/cbf_filter.hpp).
void read_filter_solver(MapReader& solver, CbfSolverParams& params) {
  solver.choice("weighting", params.weighting, kInputWeightings);
  solver.integer("grid", params.grid, 1);
  check_limit(solver, "grid", params.grid, limits::kMaxFilterGrid, std::to_string(params.grid) + " grid intervals",
              "an exact QP is solved at each grid point of an active sample");
  solver.integer("max_evaluations", params.max_evaluations, 1);
  check_limit(solver, "max_evaluations", params.max_evaluations, limits::kMaxOptimizerEvaluations,
              std::to_string(params.max_evaluations) + " evaluations", "per SLSQP polish");
  solver.real("tolerance", params.tolerance, Range::positive);
  check_resolvable(solver, "tolerance", params.tolerance, 1e-15,
                   "relative: below double precision SLSQP cannot meet it and runs to max_evaluations");
  solver.real("fallback_penalty", params.fallback_penalty, Range::positive);
}

void read_filter(MapReader& filter, Scenario& scenario) {
  filter.choice("type", scenario.filter, kFilterKinds);
  filter.real("gamma", scenario.cbf.gamma, Range::positive);
  read_section(filter, "barriers",
               [&](MapReader& barriers) { read_barriers(barriers, scenario.cbf.barriers, scenario.vehicle); });
  read_section(filter, "solver", [&](MapReader& solver) { read_filter_solver(solver, scenario.cbf.solver); });
  if (scenario.filter == FilterKind::cbf && !any_barrier(scenario.cbf.barriers))
    filter.report("barriers", filter.path_of("barriers") +
                                  ": expected at least one barrier enabled with filter.type cbf, got none");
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
  const double samples = std::floor(params.duration / params.dt) + 1.0;
  check_limit(simulation, simulation.has("duration") || !simulation.has("dt") ? "duration" : "dt", samples,
              limits::kMaxSamplesPerRun,
              short_number(samples) + " samples (duration " + short_number(params.duration) + " s / dt " +
                  short_number(params.dt) + " s)",
              "samples per run: a run keeps every sample in memory");
}

void read_integrator(MapReader& integrator, IntegratorParams& params) {
  integrator.choice("method", params.method, kIntegratorMethods);
  integrator.real("rtol", params.rtol, Range::positive);
  check_resolvable(integrator, "rtol", params.rtol, 1e-14,
                   "relative: CVODE cannot meet a relative tolerance near double precision and fails every step");
  integrator.real("atol", params.atol, Range::positive);
  integrator.integer("max_steps", params.max_steps, 1L);
  check_limit(integrator, "max_steps", static_cast<double>(params.max_steps), limits::kMaxIntegratorStepsPerSample,
              std::to_string(params.max_steps) + " steps", "CVODE steps per sample; the cap is what stops a stalled run");
}

// --- scores: computed from the run's record after it, so they change nothing in the run.

// The empirical Gramian sums its window at every sample: samples x min(window, samples) terms
// (a window longer than the run costs what the whole run costs). Only a window the file gives
// is checked against the limit: the default's cost is bounded by the limit on samples.
void read_scores(MapReader& scores, Scenario& scenario) {
  ScoreParams& params = scenario.scores;
  scores.integer("gramian_window", params.gramian_window, 2);
  if (scores.has("gramian_window")) {
    const double samples = std::round(scenario.simulation.duration / scenario.simulation.dt) + 1.0;
    const double window = static_cast<double>(params.gramian_window);
    const double terms = samples * (window < samples ? window : samples);
    check_limit(scores, "gramian_window", terms, limits::kMaxGramianTermsPerRun,
                short_number(terms) + " Gramian terms (a window of " + std::to_string(params.gramian_window) +
                    " samples at each of " + short_number(samples) + " samples)",
                "the empirical Gramian score sums its window at every sample, after the run");
  }
  scores.real("gramian_perturbation", params.gramian_perturbation, Range::positive);
  check_resolvable(scores, "gramian_perturbation", params.gramian_perturbation, 1e-9,
                   "m: the central difference of ranges of metres needs a perturbation far above their 1e-16 m spacing");
}

// A testing aid, not a model setting: makes the integrator's right-hand side non-finite from
// the given time on, so that the failure path of a run can be exercised end to end.
void read_fault(MapReader& fault, FaultInjection& params) {
  double at = std::numeric_limits<double>::quiet_NaN();  // stays NaN unless a valid time is read
  fault.real("nonfinite_derivative_at", at, Range::non_negative);
  if (!std::isnan(at)) params.nonfinite_derivative_at = at;
}

}  // namespace

void read_scenario(MapReader& root, Scenario& scenario) {
  if (!read_schema_version(root, scenario)) {
    root.accept_all_keys();
    return;
  }
  root.text("name", scenario.name);
  if (!read_vehicle(root, scenario)) {
    root.accept_all_keys();
    return;
  }
  read_section(root, "target", [&](MapReader& target) { read_target(target, scenario); });
  read_vehicle_section(root, "initial", scenario, read_initial);
  read_noise_and_ekf(root, scenario);
  read_vehicle_section(root, "controller", scenario, read_controller);
  read_section(root, "filter", [&](MapReader& filter) { read_filter(filter, scenario); });
  root.choice("feedback", scenario.feedback, kFeedbackKinds);
  read_section(root, "simulation", [&](MapReader& simulation) { read_simulation(simulation, scenario.simulation); });
  read_section(root, "integrator", [&](MapReader& integrator) { read_integrator(integrator, scenario.integrator); });
  read_section(root, "scores", [&](MapReader& scores) { read_scores(scores, scenario); });
  check_track_covers_run(root, scenario);
  read_section(root, "fault", [&](MapReader& fault) { read_fault(fault, scenario.fault); });
}

}  // namespace obs_track::io
