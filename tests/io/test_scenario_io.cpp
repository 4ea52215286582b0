// Scenario I/O: every class of bad input gives one clear, located line; defaults, the bundled
// scenarios, the commented config and the resolved YAML all agree with scenario.hpp.

#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "obs_track/control/one_step_mpc_params.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/control/barriers/covariance_barrier_params.hpp"
#include "obs_track/control/barriers/det_op_barrier_params.hpp"
#include "obs_track/vehicles/glider/glider_part.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_params.hpp"
#include "obs_track/control/barriers/min_range_barrier_params.hpp"
#include "obs_track/vehicles/unicycle/unicycle_part.hpp"
#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/did_you_mean.hpp"
#include "obs_track/io/declared_keys.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using obs_track::Scenario;
using obs_track::io::load_scenario;
using obs_track::io::scenario_to_yaml;
using obs_track::io::ScenarioError;
using obs_track::io::validate_scenario;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

// A fresh directory under the system's temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::random_device device;
    path_ = fs::temp_directory_path() / ("obs_track_io_test_" + std::to_string(device()) + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }

  // Writes `contents` to `name` in this directory and returns the file's path as a string.
  std::string write(const std::string& name, const std::string& contents) const {
    const fs::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << contents;
    return file.string();
  }

 private:
  fs::path path_;
};

// The single problem reported for `contents` (written to scenario.yaml), with its path.
struct OneProblem {
  std::string path;
  std::string message;
};

OneProblem one_problem(const TempDir& dir, const std::string& contents,
                       const std::vector<std::string>& overrides = {}) {
  const std::string path = dir.write("scenario.yaml", contents);
  const std::vector<std::string> problems = validate_scenario(path, overrides);
  INFO("problems:\n" << ScenarioError(problems).what());
  REQUIRE(problems.size() == 1);
  return {path, problems[0]};
}

std::string source_file(const std::string& relative) { return std::string(OBS_TRACK_SOURCE_DIR) + "/" + relative; }

// "'unicycle', 'glider', 'auv'": the registered vehicles as vehicle.type's refusal lists them,
// so that the message tests hold for any set of registered vehicles.
std::string quoted_vehicle_kinds() {
  std::string out;
  for (const obs_track::VehicleKind kind : obs_track::kVehicleKinds)
    out += (out.empty() ? "'" : ", '") + std::string(obs_track::to_string(kind)) + "'";
  return out;
}

void check_same_glider(const obs_track::GliderParams& a, const obs_track::GliderParams& b) {
  CHECK(a.g == b.g);
  CHECK(a.rho == b.rho);
  CHECK(a.mass == b.mass);
  CHECK(a.movable_mass == b.movable_mass);
  CHECK(a.offset_mass == b.offset_mass);
  CHECK(a.offset_mass_z == b.offset_mass_z);
  CHECK(a.inertia == b.inertia);
  CHECK(a.rate_damping == b.rate_damping);
  CHECK(a.area == b.area);
  CHECK(a.cd0 == b.cd0);
  CHECK(a.cd_alpha == b.cd_alpha);
  CHECK(a.cd_delta == b.cd_delta);
  CHECK(a.cfs_beta == b.cfs_beta);
  CHECK(a.cfs_delta == b.cfs_delta);
  CHECK(a.cl0 == b.cl0);
  CHECK(a.cl_alpha == b.cl_alpha);
  CHECK(a.lift_cos_alpha == b.lift_cos_alpha);
  CHECK(a.cm0 == b.cm0);
  CHECK(a.cmp_alpha == b.cmp_alpha);
  CHECK(a.cmr_beta == b.cmr_beta);
  CHECK(a.cmy_beta == b.cmy_beta);
  CHECK(a.cmy_delta == b.cmy_delta);
  CHECK(a.flow_scale == b.flow_scale);
  CHECK(a.kq == b.kq);
  CHECK(a.m0_max == b.m0_max);
  CHECK(a.rp1_max == b.rp1_max);
  CHECK(a.delta_max == b.delta_max);
  CHECK(a.actuators.slew_limits == b.actuators.slew_limits);
  CHECK(a.actuators.pump_rate == b.actuators.pump_rate);
  CHECK(a.actuators.mass_rate == b.actuators.mass_rate);
  CHECK(a.actuators.tail_rate == b.actuators.tail_rate);
  CHECK(a.actuators.gain == b.actuators.gain);
}

void check_same_backstepping(const obs_track::BacksteppingParams& a, const obs_track::BacksteppingParams& b) {
  CHECK(a.k_o == b.k_o);
  CHECK(a.c == b.c);
  CHECK(a.k_z == b.k_z);
  CHECK(a.k_1 == b.k_1);
  CHECK(a.k_xi == b.k_xi);
  CHECK(a.k_3 == b.k_3);
  CHECK(a.k_eta == b.k_eta);
  CHECK(a.lookahead == b.lookahead);
  CHECK(a.turn_gain == b.turn_gain);
  CHECK(a.pitch_ref == b.pitch_ref);
  CHECK(a.depth_top == b.depth_top);
  CHECK(a.depth_bottom == b.depth_bottom);
  CHECK(a.depth_rate == b.depth_rate);
  CHECK(a.depth_reference == b.depth_reference);
}

// Every field of a Scenario but source_path (which says where it was read, not what it is).
// When a field is added to scenario.hpp, add it here, to the schema and to the writer.
void check_same_fields(const Scenario& a, const Scenario& b) {
  // Only the chosen vehicle's Spec exists (Scenario::vehicle_spec).
  CHECK(a.schema_version == b.schema_version);
  CHECK(a.name == b.name);
  CHECK(a.vehicle == b.vehicle);
  if (a.vehicle == obs_track::vehicle_kind_of<obs_track::UnicyclePart>()) {
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).vehicle.speed_max == obs_track::spec_of<obs_track::UnicyclePart>(b).vehicle.speed_max);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).vehicle.turn_rate_max == obs_track::spec_of<obs_track::UnicyclePart>(b).vehicle.turn_rate_max);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).vehicle.accel_max == obs_track::spec_of<obs_track::UnicyclePart>(b).vehicle.accel_max);
  }
  if (a.vehicle == obs_track::vehicle_kind_of<obs_track::GliderPart>()) {
    check_same_glider(obs_track::spec_of<obs_track::GliderPart>(a).vehicle, obs_track::spec_of<obs_track::GliderPart>(b).vehicle);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).initial.depth == obs_track::spec_of<obs_track::GliderPart>(b).initial.depth);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).initial.trim_m0 == obs_track::spec_of<obs_track::GliderPart>(b).initial.trim_m0);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).initial.trim_rp1 == obs_track::spec_of<obs_track::GliderPart>(b).initial.trim_rp1);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).noise.range_std == obs_track::spec_of<obs_track::GliderPart>(b).noise.range_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).noise.depth_std == obs_track::spec_of<obs_track::GliderPart>(b).noise.depth_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).noise.attitude_std == obs_track::spec_of<obs_track::GliderPart>(b).noise.attitude_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).noise.velocity_std == obs_track::spec_of<obs_track::GliderPart>(b).noise.velocity_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).noise.rate_std == obs_track::spec_of<obs_track::GliderPart>(b).noise.rate_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).ekf.process_std == obs_track::spec_of<obs_track::GliderPart>(b).ekf.process_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).ekf.initial_std == obs_track::spec_of<obs_track::GliderPart>(b).ekf.initial_std);
    CHECK(obs_track::spec_of<obs_track::GliderPart>(a).ekf.range_std == obs_track::spec_of<obs_track::GliderPart>(b).ekf.range_std);
    check_same_backstepping(obs_track::spec_of<obs_track::GliderPart>(a).backstepping, obs_track::spec_of<obs_track::GliderPart>(b).backstepping);
  }
  CHECK(a.target.type == b.target.type);
  CHECK(a.target.as<obs_track::Figure8Params>().amplitude_x == b.target.as<obs_track::Figure8Params>().amplitude_x);
  CHECK(a.target.as<obs_track::Figure8Params>().amplitude_y == b.target.as<obs_track::Figure8Params>().amplitude_y);
  CHECK(a.target.as<obs_track::Figure8Params>().period == b.target.as<obs_track::Figure8Params>().period);
  CHECK(a.target.as<obs_track::Figure8Params>().center[0] == b.target.as<obs_track::Figure8Params>().center[0]);
  CHECK(a.target.as<obs_track::Figure8Params>().center[1] == b.target.as<obs_track::Figure8Params>().center[1]);
  CHECK(a.target.as<obs_track::Figure8Params>().depth == b.target.as<obs_track::Figure8Params>().depth);
  CHECK(a.initial.relative_position == b.initial.relative_position);
  CHECK(a.initial.heading == b.initial.heading);
  CHECK(a.initial.speed == b.initial.speed);
  CHECK(a.initial.estimate_offset == b.initial.estimate_offset);
  CHECK(a.noise.seed == b.noise.seed);
  if (a.vehicle == obs_track::vehicle_kind_of<obs_track::UnicyclePart>()) {
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).noise.range_std == obs_track::spec_of<obs_track::UnicyclePart>(b).noise.range_std);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).noise.heading_std == obs_track::spec_of<obs_track::UnicyclePart>(b).noise.heading_std);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).noise.speed_std == obs_track::spec_of<obs_track::UnicyclePart>(b).noise.speed_std);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).ekf.process_std == obs_track::spec_of<obs_track::UnicyclePart>(b).ekf.process_std);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).ekf.initial_std == obs_track::spec_of<obs_track::UnicyclePart>(b).ekf.initial_std);
    CHECK(obs_track::spec_of<obs_track::UnicyclePart>(a).ekf.measurement_std == obs_track::spec_of<obs_track::UnicyclePart>(b).ekf.measurement_std);
  }
  CHECK(a.estimator == b.estimator);
  CHECK(a.nominal == b.nominal);
  CHECK(a.nominals.of<obs_track::OneStepMpcParams>().turn_rate_grid == b.nominals.of<obs_track::OneStepMpcParams>().turn_rate_grid);
  CHECK(a.nominals.of<obs_track::OneStepMpcParams>().turn_rate_tolerance == b.nominals.of<obs_track::OneStepMpcParams>().turn_rate_tolerance);
  CHECK(a.nominals.of<obs_track::ObservabilityMpcParams>().horizon == b.nominals.of<obs_track::ObservabilityMpcParams>().horizon);
  CHECK(a.nominals.of<obs_track::ObservabilityMpcParams>().beta == b.nominals.of<obs_track::ObservabilityMpcParams>().beta);
  CHECK(a.nominals.of<obs_track::ObservabilityMpcParams>().max_evaluations == b.nominals.of<obs_track::ObservabilityMpcParams>().max_evaluations);
  CHECK(a.nominals.of<obs_track::ObservabilityMpcParams>().tolerance == b.nominals.of<obs_track::ObservabilityMpcParams>().tolerance);
  CHECK(a.nominals.of<obs_track::ObservabilityMpcParams>().metric == b.nominals.of<obs_track::ObservabilityMpcParams>().metric);
  CHECK(a.nominals.of<obs_track::ObservabilityMpcParams>().prediction_step == b.nominals.of<obs_track::ObservabilityMpcParams>().prediction_step);
  CHECK(a.filter == b.filter);
  CHECK(a.cbf.gamma == b.cbf.gamma);
  const obs_track::BarrierParams &ba = a.cbf.barriers, &bb = b.cbf.barriers;
  CHECK(ba.of<obs_track::DetOpBarrierParams>().enabled == bb.of<obs_track::DetOpBarrierParams>().enabled);
  CHECK(ba.of<obs_track::DetOpBarrierParams>().margin == bb.of<obs_track::DetOpBarrierParams>().margin);
  CHECK(ba.of<obs_track::DetOpBarrierParams>().soft == bb.of<obs_track::DetOpBarrierParams>().soft);
  CHECK(ba.of<obs_track::DetOpBarrierParams>().penalty == bb.of<obs_track::DetOpBarrierParams>().penalty);
  CHECK(ba.of<obs_track::DetOpBarrierParams>().input == bb.of<obs_track::DetOpBarrierParams>().input);
  CHECK(ba.of<obs_track::InverseConditionBarrierParams>().enabled == bb.of<obs_track::InverseConditionBarrierParams>().enabled);
  CHECK(ba.of<obs_track::InverseConditionBarrierParams>().threshold == bb.of<obs_track::InverseConditionBarrierParams>().threshold);
  CHECK(ba.of<obs_track::InverseConditionBarrierParams>().soft == bb.of<obs_track::InverseConditionBarrierParams>().soft);
  CHECK(ba.of<obs_track::InverseConditionBarrierParams>().penalty == bb.of<obs_track::InverseConditionBarrierParams>().penalty);
  CHECK(ba.of<obs_track::CovarianceBarrierParams>().enabled == bb.of<obs_track::CovarianceBarrierParams>().enabled);
  CHECK(ba.of<obs_track::CovarianceBarrierParams>().trace_max == bb.of<obs_track::CovarianceBarrierParams>().trace_max);
  CHECK(ba.of<obs_track::CovarianceBarrierParams>().rate == bb.of<obs_track::CovarianceBarrierParams>().rate);
  CHECK(ba.of<obs_track::CovarianceBarrierParams>().soft == bb.of<obs_track::CovarianceBarrierParams>().soft);
  CHECK(ba.of<obs_track::CovarianceBarrierParams>().penalty == bb.of<obs_track::CovarianceBarrierParams>().penalty);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().enabled == bb.of<obs_track::MinRangeBarrierParams>().enabled);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().distance == bb.of<obs_track::MinRangeBarrierParams>().distance);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().buffer == bb.of<obs_track::MinRangeBarrierParams>().buffer);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().estimate_sigmas == bb.of<obs_track::MinRangeBarrierParams>().estimate_sigmas);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().rate == bb.of<obs_track::MinRangeBarrierParams>().rate);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().soft == bb.of<obs_track::MinRangeBarrierParams>().soft);
  CHECK(ba.of<obs_track::MinRangeBarrierParams>().penalty == bb.of<obs_track::MinRangeBarrierParams>().penalty);
  CHECK(a.feedback == b.feedback);
  CHECK(a.simulation.duration == b.simulation.duration);
  CHECK(a.simulation.dt == b.simulation.dt);
  CHECK(a.integrator.method == b.integrator.method);
  CHECK(a.integrator.rtol == b.integrator.rtol);
  CHECK(a.integrator.atol == b.integrator.atol);
  CHECK(a.integrator.max_steps == b.integrator.max_steps);
  CHECK(a.scores.gramian_window == b.scores.gramian_window);
  CHECK(a.scores.gramian_perturbation == b.scores.gramian_perturbation);
  CHECK(a.fault.nonfinite_derivative_at == b.fault.nonfinite_derivative_at);
}

Scenario defaults_named(const std::string& name, obs_track::VehicleKind vehicle = obs_track::VehicleKind::unicycle) {
  Scenario scenario = obs_track::default_scenario(vehicle);
  scenario.name = name;
  return scenario;
}

// The dotted paths of every scalar and list in a YAML map: "vehicle.speed_max", "ekf.process_std".
void collect_key_paths(const YAML::Node& map, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string path = prefix + it->first.Scalar();
    if (it->second.IsMap()) {
      collect_key_paths(it->second, path + ".", out);
    } else {
      out.insert(path);
    }
  }
}

// The YAML text without its comment lines (which say where it came from).
std::string without_comments(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string kept, line;
  while (std::getline(in, line))
    if (!line.starts_with("#")) kept += line + "\n";
  return kept;
}

constexpr const char* kMinimal = "schema_version: 1\nvehicle: {type: unicycle}\n";
constexpr const char* kMinimalGlider = "schema_version: 1\nvehicle: {type: glider}\n";

const std::vector<std::string> kTableStems = {"state_nocbf", "output_nocbf", "state_cbf", "output_cbf"};

}  // namespace

// --- the file itself -------------------------------------------------------------------------

TEST_CASE("a missing file is reported with its path and the system's reason", "[io]") {
  TempDir dir;
  const std::string path = (dir.path() / "nowhere.yaml").string();
  const std::vector<std::string> problems = validate_scenario(path);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0] == path + ": cannot read file (No such file or directory)");
  CHECK_THROWS_WITH(load_scenario(path), path + ": cannot read file (No such file or directory)");
}

TEST_CASE("a directory given as the scenario is reported", "[io]") {
  TempDir dir;
  const std::vector<std::string> problems = validate_scenario(dir.path().string());
  REQUIRE(problems.size() == 1);
  CHECK(problems[0] == dir.path().string() + ": cannot read file (it is a directory)");
}

TEST_CASE("a YAML syntax error names the file, its 1-based line and column, and yaml-cpp's message", "[io]") {
  TempDir dir;
  const auto [path, message] = one_problem(dir, "schema_version: 1\nfilter: {type: cbf\n");
  CHECK_THAT(message, StartsWith(path + ":3:1: YAML syntax error: "));
  CHECK_THAT(message, Contains("flow"));
}

TEST_CASE("an empty file, or one with only comments, is reported as empty", "[io]") {
  TempDir dir;
  for (const std::string contents : {"", "# nothing but a comment\n", "---\n"}) {
    const auto [path, message] = one_problem(dir, contents);
    CHECK(message == path + ": the file is empty (a scenario needs at least 'schema_version: 1')");
  }
}

TEST_CASE("the top level must be a map", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "- schema_version: 1\n- vehicle: unicycle\n");
    CHECK(message == path + ":1:1: expected a map of settings at the top level, got a list of 2 items");
  }
  {
    const auto [path, message] = one_problem(dir, "just some words\n");
    CHECK(message == path + ":1:1: expected a map of settings at the top level, got 'just some words'");
  }
}

TEST_CASE("a file with two YAML documents is refused at the second", "[io]") {
  TempDir dir;
  const auto [path, message] = one_problem(dir, "schema_version: 1\n---\nschema_version: 1\n");
  CHECK(message == path + ":3:1: expected one YAML document, found 2 (a second starts here)");
}

// --- keys --------------------------------------------------------------------------------------

TEST_CASE("an unknown key gets a 'did you mean' among the keys valid at its level", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nfilter:\n  type: cbf\n  gama: 0.2\n");
    CHECK(message == path + ":4:3: unknown key 'filter.gama' (did you mean 'gamma'?)");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nsimulaton:\n  dt: 0.1\n");
    CHECK(message == path + ":2:1: unknown key 'simulaton' (did you mean 'simulation'?)");
  }
  {
    const auto [path, message] =
        one_problem(dir, "schema_version: 1\ncontroller:\n  one_step_mpc: {turn_rate_grd: 11}\n");
    CHECK(message == path + ":3:18: unknown key 'controller.one_step_mpc.turn_rate_grd' for vehicle.type unicycle (did you mean 'turn_rate_grid'?)");
  }
  {
    const auto [path, message] =
        one_problem(dir, "schema_version: 1\ncontroller:\n  observability_mpc:\n    horizn: 4\n");
    // Its keys differ between the vehicles (the glider's prediction_step), so it says which it judged.
    CHECK(message == path + ":4:5: unknown key 'controller.observability_mpc.horizn' for vehicle.type unicycle "
                            "(did you mean 'horizon'?)");
  }
  {
    // The RK4 step of the prediction exists only for the glider.
    const auto [path, message] =
        one_problem(dir, "schema_version: 1\ncontroller:\n  observability_mpc:\n    prediction_step: 0.1\n");
    CHECK(message == path + ":4:5: unknown key 'controller.observability_mpc.prediction_step' for vehicle.type "
                            "unicycle (it is for vehicle.type glider; valid here: horizon, beta, metric, "
                            "max_evaluations, tolerance, method)");
  }
}

TEST_CASE("an unknown key with no close match lists the valid keys", "[io]") {
  TempDir dir;
  const auto [path, message] = one_problem(dir, "schema_version: 1\nfilter:\n  colour: blue\n");
  CHECK(message == path + ":3:3: unknown key 'filter.colour' (valid here: type, gamma, barriers, solver)");
}

TEST_CASE("filter.solver: its keys are read, checked and written back", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nfilter:\n  solver:\n    grid: 0\n");
    CHECK(message.find("filter.solver.grid") != std::string::npos);
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nfilter:\n  solver:\n    weighting: diagonal\n");
    CHECK(message.find("filter.solver.weighting") != std::string::npos);
    CHECK(message.find("unit") != std::string::npos);
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nfilter:\n  solver:\n    tolerance: -1\n");
    CHECK(message.find("filter.solver.tolerance") != std::string::npos);
  }
  // The glider's default weighs each input by its bound, the unicycle's in its own units.
  CHECK(obs_track::default_scenario(obs_track::VehicleKind::glider).cbf.solver.weighting == obs_track::InputWeighting::box);
  CHECK(obs_track::default_scenario(obs_track::VehicleKind::unicycle).cbf.solver.weighting == obs_track::InputWeighting::unit);
}

TEST_CASE("the scores section takes gramian_window and gramian_perturbation only", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nscores:\n  gramian_windw: 20\n");
    CHECK(message == path + ":3:3: unknown key 'scores.gramian_windw' (did you mean 'gramian_window'?)");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nscores:\n  epsilon: 0.1\n");
    CHECK(message == path + ":3:3: unknown key 'scores.epsilon' (valid here: gramian_window, gramian_perturbation, settle_time)");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nscore:\n  gramian_window: 20\n");
    CHECK(message == path + ":2:1: unknown key 'score' (did you mean 'scores'?)");
  }
  const std::string path =
      dir.write("scores.yaml", "schema_version: 1\nvehicle: {type: glider}\nscores: {gramian_window: 25, gramian_perturbation: 0.2}\n");
  const Scenario loaded = load_scenario(path);
  CHECK(loaded.scores.gramian_window == 25);
  CHECK(loaded.scores.gramian_perturbation == 0.2);
  const Scenario overridden = load_scenario(path, {"scores.gramian_window=3"});
  CHECK(overridden.scores.gramian_window == 3);
  CHECK(overridden.scores.gramian_perturbation == 0.2);
  const std::vector<std::string> problems = validate_scenario(path, {"scores.gramian_perturbation=0"});
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], Contains("--set scores.gramian_perturbation=0: scores.gramian_perturbation: expected a number in [1e-09, 10000] (m: the central difference of ranges of metres needs a perturbation far above their 1e-16 m spacing, and one of 10 km is no derivative), got '0'"));
}

TEST_CASE("a duplicate key is reported at its second occurrence", "[io]") {
  TempDir dir;
  const auto [path, message] = one_problem(dir, "schema_version: 1\nfeedback: state\nfeedback: output\n");
  CHECK(message == path + ":3:1: duplicate key 'feedback' (first given at line 2)");
}

// --- types -------------------------------------------------------------------------------------

TEST_CASE("a value of the wrong type names the key path, the expected type and what was found", "[io]") {
  TempDir dir;
  struct Case {
    std::string yaml;
    std::string expected;  // after "PATH:"
  };
  const std::vector<Case> cases = {
      {"simulation:\n  dt: abc\n", "3:7: simulation.dt: expected a number, got 'abc'"},
      {"noise:\n  range_std: '0.2'\n", "3:14: noise.range_std: expected a number, got the quoted text '0.2'"},
      {"ekf:\n  process_std: {x: 1}\n", "3:16: ekf.process_std: expected a list of 4 numbers >= 0, got a map"},
      {"ekf:\n  initial_std: [1, 2, 3]\n", "3:16: ekf.initial_std: expected a list of 4 numbers > 0, got a list of 3 items"},
      {"target:\n  center: 0\n", "3:11: target.center: expected a list of 2 numbers, got '0'"},
      {"controller:\n  one_step_mpc:\n    turn_rate_grid: 41.5\n",
       "4:21: controller.one_step_mpc.turn_rate_grid: expected an integer, got '41.5'"},
      {"integrator:\n  max_steps: 1e4\n", "3:14: integrator.max_steps: expected an integer, got '1e4'"},
      {"controller:\n  observability_mpc: {horizon: 2.5}\n",
       "3:32: controller.observability_mpc.horizon: expected an integer, got '2.5'"},
      {"controller:\n  observability_mpc: {beta: high}\n",
       "3:29: controller.observability_mpc.beta: expected a number, got 'high'"},
      {"controller:\n  observability_mpc: 5\n", "3:22: controller.observability_mpc: expected a map, got '5'"},
      {"controller:\n  observability_mpc: {metric: det}\n",
       "3:31: controller.observability_mpc.metric: expected one of 'barrier', 'inverse_condition', got 'det'"},
      {"vehicle: unicycle\n", "2:10: vehicle: expected a map, got 'unicycle'"},
      {"filter: [cbf]\n", "2:9: filter: expected a map, got a list of 1 item"},
      {"name: [a]\n", "2:7: name: expected text, got a list of 1 item"},
      {"filter:\n  gamma:\n  type: cbf\n", "3:3: filter.gamma: expected a number, got nothing"},
      {"feedback: {type: state}\n", "2:11: feedback: expected one of 'state', 'output', got a map"},
      {"scores:\n  gramian_window: 12.5\n", "3:19: scores.gramian_window: expected an integer, got '12.5'"},
      {"scores:\n  gramian_perturbation: 1cm\n", "3:25: scores.gramian_perturbation: expected a number, got '1cm'"},
      {"scores: [10]\n", "2:9: scores: expected a map, got a list of 1 item"},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const auto [path, message] = one_problem(dir, "schema_version: 1\n" + c.yaml);
    CHECK(message == path + ":" + c.expected);
  }
}

TEST_CASE("NaN and infinite values are refused as not finite", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nsimulation:\n  dt: .nan\n");
    CHECK(message == path + ":3:7: simulation.dt: expected a finite number, got '.nan'");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nekf:\n  process_std: [0.1, -.inf, 0, 0]\n");
    CHECK(message == path + ":3:22: ekf.process_std[1]: expected a finite number, got '-.inf'");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\ninitial:\n  heading: 1e999\n");
    CHECK(message == path + ":3:12: initial.heading: expected a finite number, got '1e999'");
  }
}

// --- ranges ------------------------------------------------------------------------------------

TEST_CASE("values out of range say what range is expected", "[io]") {
  TempDir dir;
  struct Case {
    std::string yaml;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"noise:\n  range_std: -0.1\n", "3:14: noise.range_std: expected a number >= 0, got '-0.1'"},
      {"simulation:\n  dt: 0\n", "3:7: simulation.dt: expected a number > 0, got '0'"},
      {"simulation:\n  dt: -0.2\n", "3:7: simulation.dt: expected a number > 0, got '-0.2'"},
      {"ekf:\n  initial_std: [0.5, 0, 0.05, 0.02]\n", "3:22: ekf.initial_std[1]: expected a number > 0, got '0'"},
      {"noise:\n  seed: -1\n", "3:9: noise.seed: expected an integer >= 0, got '-1'"},
      {"noise:\n  seed: 18446744073709551616\n",
       "3:9: noise.seed: expected an integer from 0 to 18446744073709551615, got '18446744073709551616'"},
      {"controller:\n  one_step_mpc:\n    turn_rate_grid: 2\n",
       "4:21: controller.one_step_mpc.turn_rate_grid: expected an integer >= 3, got '2'"},
      {"integrator:\n  max_steps: 0\n", "3:14: integrator.max_steps: expected an integer >= 1, got '0'"},
      {"controller:\n  observability_mpc:\n    horizon: 0\n",
       "4:14: controller.observability_mpc.horizon: expected an integer >= 1, got '0'"},
      {"controller:\n  observability_mpc:\n    horizon: 51\n",
       "4:14: controller.observability_mpc.horizon: a horizon of 51 steps is above the limit of 50 (an SLSQP "
       "problem in N (glider) or 2 N (unicycle) inputs is solved at every sample); pass --force to lift the limits"},
      {"controller:\n  observability_mpc:\n    horizon: 99999999999\n",
       "4:14: controller.observability_mpc.horizon: expected an integer from 1 to 2147483647, got '99999999999'"},
      {"controller:\n  observability_mpc:\n    beta: 1.5\n",
       "4:11: controller.observability_mpc.beta: expected a number in [0, 1], got '1.5'"},
      {"controller:\n  observability_mpc:\n    beta: -0.1\n",
       "4:11: controller.observability_mpc.beta: expected a number in [0, 1], got '-0.1'"},
      {"controller:\n  observability_mpc:\n    max_evaluations: 0\n",
       "4:22: controller.observability_mpc.max_evaluations: expected an integer >= 1, got '0'"},
      {"controller:\n  observability_mpc:\n    tolerance: 0\n",
       "4:16: controller.observability_mpc.tolerance: expected a number in [1e-15, 1] (relative: below double precision SLSQP cannot meet it and runs to max_evaluations; 1 is the whole input), got '0'"},
      {"controller:\n  observability_mpc:\n    tolerance: -1e-8\n",
       "4:16: controller.observability_mpc.tolerance: expected a number in [1e-15, 1] (relative: below double precision SLSQP cannot meet it and runs to max_evaluations; 1 is the whole input), got '-1e-8'"},
      {"filter:\n  type: cbff\n", "3:9: filter.type: expected one of 'none', 'cbf', got 'cbff' (did you mean 'cbf'?)"},
      {"filter:\n  type: CBF\n", "3:9: filter.type: expected one of 'none', 'cbf', got 'CBF' (did you mean 'cbf'?)"},
      {"integrator:\n  method: rk4\n", "3:11: integrator.method: expected one of 'adams', 'bdf', got 'rk4'"},
      {"vehicle:\n  type: boat\n  wing: 1\n", "3:9: vehicle.type: expected one of " + quoted_vehicle_kinds() + ", got 'boat'"},
      {"initial:\n  speed: -0.5\n", "3:10: initial.speed: expected a speed within +-vehicle.speed_max = 0.3, got '-0.5'"},
      {"simulation:\n  duration: 250.1\n",
       "3:13: simulation.duration: expected a whole multiple of simulation.dt = 0.2 (1250.5 steps), got '250.1'"},
      {"simulation:\n  dt: 0.3\n", "3:7: simulation.dt: expected a divisor of simulation.duration = 250 (833.333 steps), got '0.3'"},
      {"simulation:\n  duration: 0.1\n",
       "3:13: simulation.duration: expected a whole multiple of simulation.dt = 0.2 (0.5 steps), got '0.1'"},
      {"scores:\n  gramian_window: 1\n", "3:19: scores.gramian_window: expected an integer >= 2, got '1'"},
      {"scores:\n  gramian_window: -10\n", "3:19: scores.gramian_window: expected an integer >= 2, got '-10'"},
      {"scores:\n  gramian_perturbation: 0\n", "3:25: scores.gramian_perturbation: expected a number in [1e-09, 10000] (m: the central difference of ranges of metres needs a perturbation far above their 1e-16 m spacing, and one of 10 km is no derivative), got '0'"},
      {"scores:\n  gramian_perturbation: -0.01\n",
       "3:25: scores.gramian_perturbation: expected a number in [1e-09, 10000] (m: the central difference of ranges of metres needs a perturbation far above their 1e-16 m spacing, and one of 10 km is no derivative), got '-0.01'"},
      {"scores:\n  gramian_perturbation: .inf\n",
       "3:25: scores.gramian_perturbation: expected a finite number, got '.inf'"},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const auto [path, message] = one_problem(dir, "schema_version: 1\n" + c.yaml);
    CHECK(message == path + ":" + c.expected);
  }
}

TEST_CASE("duration may be a multiple of dt up to rounding", "[io]") {
  TempDir dir;
  const std::string path = dir.write("s.yaml", "schema_version: 1\nsimulation: {duration: 0.3, dt: 0.1}\n");
  CHECK(validate_scenario(path).empty());
  const std::string exact = dir.write("t.yaml", "schema_version: 1\nsimulation: {duration: 100, dt: 0.05}\n");
  CHECK(validate_scenario(exact).empty());
}

TEST_CASE("schema_version is required and must be 1", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "feedback: state\n");
    CHECK(message == path + ":1:1: schema_version: missing (a scenario file must say 'schema_version: 1')");
  }
  {
    // Another version's keys are not checked against this schema: one line, not a flood.
    const auto [path, message] = one_problem(dir, "schema_version: 2\nnew_section: {a: 1}\n");
    CHECK(message == path + ":1:17: schema_version: expected 1 (the only schema version this obs_track reads), got '2'");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: one\n");
    CHECK(message == path + ":1:17: schema_version: expected an integer, got 'one'");
  }
}

TEST_CASE("a zero noise std needs an explicit ekf.measurement_std", "[io]") {
  TempDir dir;
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\nnoise:\n  range_std: 0\n");
    CHECK(message == path + ":3:14: ekf.measurement_std: must be given when noise.range_std is 0 "
                            "(it defaults to the noise stds, and a zero std makes the EKF's R singular)");
  }
  const std::string given =
      dir.write("given.yaml", "schema_version: 1\nnoise: {range_std: 0}\nekf: {measurement_std: [0.1, 0.02, 0.01]}\n");
  CHECK(obs_track::spec_of<obs_track::UnicyclePart>(load_scenario(given)).ekf.measurement_std == std::array{0.1, 0.02, 0.01});
  const std::string derived = dir.write("derived.yaml", "schema_version: 1\nnoise: {range_std: 0.5, speed_std: 0.03}\n");
  CHECK(obs_track::spec_of<obs_track::UnicyclePart>(load_scenario(derived)).ekf.measurement_std == std::array{0.5, 0.02, 0.03});
}

TEST_CASE("all the problems of a file are reported, in file order, not just the first", "[io]") {
  TempDir dir;
  const std::string path = dir.write("many.yaml",
                                     "schema_version: 1\n"
                                     "simulation:\n"
                                     "  dt: abc\n"
                                     "filter:\n"
                                     "  gama: 0.2\n"
                                     "  type: maybe\n"
                                     "noise: {seed: 1.5, range_std: -1}\n");
  const std::vector<std::string> expected = {
      path + ":3:7: simulation.dt: expected a number, got 'abc'",
      path + ":5:3: unknown key 'filter.gama' (did you mean 'gamma'?)",
      path + ":6:9: filter.type: expected one of 'none', 'cbf', got 'maybe'",
      path + ":7:15: noise.seed: expected an integer, got '1.5'",
      path + ":7:31: noise.range_std: expected a number >= 0, got '-1'",
  };
  CHECK(validate_scenario(path) == expected);
  try {
    load_scenario(path);
    FAIL("load_scenario accepted a bad file");
  } catch (const ScenarioError& error) {
    CHECK(error.errors() == expected);
    std::string joined;
    for (const std::string& line : expected) joined += (joined.empty() ? "" : "\n") + line;
    CHECK(std::string(error.what()) == joined);
  }
}

// --- overrides ---------------------------------------------------------------------------------

TEST_CASE("overrides set values, create missing sections, and later ones win", "[io]") {
  TempDir dir;
  const std::string path = dir.write("base.yaml", kMinimal);
  const Scenario s = load_scenario(path, {"filter.gamma=0.2", "noise.seed=7", "ekf.process_std=[0.01,0.01,0.01,0.01]",
                                          "controller.one_step_mpc.turn_rate_grid=11", "feedback=state",
                                          "feedback=output", "name=with override"});
  CHECK(s.cbf.gamma == 0.2);
  CHECK(s.noise.seed == 7);
  CHECK(obs_track::spec_of<obs_track::UnicyclePart>(s).ekf.process_std == std::array{0.01, 0.01, 0.01, 0.01});
  CHECK(s.nominals.of<obs_track::OneStepMpcParams>().turn_rate_grid == 11);
  CHECK(s.feedback == obs_track::FeedbackKind::output);
  CHECK(s.name == "with override");
}

TEST_CASE("an override replaces a bad value in the file", "[io]") {
  TempDir dir;
  const std::string path = dir.write("bad.yaml", "schema_version: 1\nsimulation:\n  dt: abc\n");
  CHECK(validate_scenario(path, {"simulation.dt=0.1"}).empty());
}

TEST_CASE("problems in overridden values name the --set argument", "[io]") {
  TempDir dir;
  const std::string path = dir.write("base.yaml", kMinimal);
  auto problems_with = [&](const std::string& argument) {
    const std::vector<std::string> problems = validate_scenario(path, {argument});
    INFO(argument);
    REQUIRE(problems.size() == 1);
    return problems[0];
  };
  CHECK(problems_with("filter.gama=0.2") == "--set filter.gama=0.2: unknown key 'filter.gama' (did you mean 'gamma'?)");
  CHECK(problems_with("simulation.dt=abc") == "--set simulation.dt=abc: simulation.dt: expected a number, got 'abc'");
  CHECK(problems_with("ekf.process_std=[1,2]") ==
        "--set ekf.process_std=[1,2]: ekf.process_std: expected a list of 4 numbers >= 0, got a list of 2 items");
  CHECK(problems_with("filter={type: cbf, gamma: -1}") ==
        "--set filter={type: cbf, gamma: -1}: filter.gamma: expected a number > 0, got '-1'");
  CHECK_THAT(problems_with("colour.red=1"), StartsWith("--set colour.red=1: unknown key 'colour' (valid here: schema_version, name, vehicle,"));
  CHECK(problems_with("vehicle.type.x=1") ==
        "--set vehicle.type.x=1: cannot set 'vehicle.type.x': 'vehicle.type' is not a map (it is 'unicycle')");
  CHECK_THAT(problems_with("filter.gamma=[1,"), StartsWith("--set filter.gamma=[1,: YAML syntax error in the value: "));
}

TEST_CASE("a malformed override is reported", "[io]") {
  TempDir dir;
  const std::string path = dir.write("base.yaml", kMinimal);
  const std::vector<std::string> problems = validate_scenario(path, {"filtergamma", "=0.2", "filter..gamma=1"});
  const std::vector<std::string> expected = {
      "--set filtergamma: expected KEY.PATH=VALUE, as in filter.gamma=0.2 (no '=' found)",
      "--set =0.2: expected KEY.PATH=VALUE, as in filter.gamma=0.2 (the key is empty)",
      "--set filter..gamma=1: expected KEY.PATH=VALUE, as in filter.gamma=0.2 (empty name in the key path)",
  };
  CHECK(problems == expected);
}

TEST_CASE("file positions stay on the file's own values beside overridden ones", "[io]") {
  TempDir dir;
  const std::string path = dir.write("mixed.yaml", "schema_version: 1\nfilter:\n  type: cbff\n");
  const std::vector<std::string> problems = validate_scenario(path, {"filter.gamma=0"});
  const std::vector<std::string> expected = {
      path + ":3:9: filter.type: expected one of 'none', 'cbf', got 'cbff' (did you mean 'cbf'?)",
      "--set filter.gamma=0: filter.gamma: expected a number > 0, got '0'",
  };
  CHECK(problems == expected);
}

// --- the glider: its own keys, defaults and checks ---------------------------------------------

TEST_CASE("a minimal glider file gives the glider's defaults", "[io]") {
  TempDir dir;
  const Scenario loaded = load_scenario(dir.write("glider_case.yaml", kMinimalGlider));
  check_same_fields(loaded, defaults_named("glider_case", obs_track::VehicleKind::glider));
  CHECK(loaded.vehicle == obs_track::VehicleKind::glider);
  CHECK(loaded.nominal == obs_track::NominalKind::backstepping);
  CHECK(loaded.cbf.gamma == 0.5);
  CHECK(loaded.target.as<obs_track::Figure8Params>().amplitude_x == 4.0);
  CHECK(loaded.target.as<obs_track::Figure8Params>().amplitude_y == 2.0);
  CHECK(obs_track::spec_of<obs_track::GliderPart>(loaded).vehicle.delta_max == std::numbers::pi / 4.0);

  // The type decides the defaults wherever it stands in the file, and an override can set it.
  const std::string late = dir.write("late.yaml", "schema_version: 1\nfilter: {type: cbf}\nvehicle: {type: glider}\n");
  CHECK(load_scenario(late).cbf.gamma == 0.5);
  CHECK(load_scenario(dir.write("u.yaml", kMinimal), {"vehicle.type=glider"}).nominal ==
        obs_track::NominalKind::backstepping);
}

TEST_CASE("the glider's EKF range std defaults to its noise range std", "[io]") {
  TempDir dir;
  const std::string derived =
      dir.write("derived.yaml", "schema_version: 1\nvehicle: {type: glider}\nnoise: {range_std: 0.4}\n");
  CHECK(obs_track::spec_of<obs_track::GliderPart>(load_scenario(derived)).ekf.range_std == 0.4);
  const auto [path, message] =
      one_problem(dir, "schema_version: 1\nvehicle: {type: glider}\nnoise:\n  range_std: 0\n");
  CHECK(message == path + ":4:14: ekf.range_std: must be given when noise.range_std is 0 "
                          "(it defaults to noise.range_std, and a zero std makes the EKF's R singular)");
  const std::string given =
      dir.write("given.yaml", "schema_version: 1\nvehicle: {type: glider}\nnoise: {range_std: 0}\nekf: {range_std: 0.1}\n");
  CHECK(obs_track::spec_of<obs_track::GliderPart>(load_scenario(given)).ekf.range_std == 0.1);
}

TEST_CASE("a key of the other vehicle is unknown, and the message says whose it is", "[io]") {
  TempDir dir;
  struct Case {
    std::string yaml;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"vehicle: {type: glider}\nnoise:\n  heading_std: 0.02\n",
       "4:3: unknown key 'noise.heading_std' for vehicle.type glider (it is for vehicle.type unicycle, vehicle.type auv, vehicle.type rov, vehicle.type speed_unicycle; "
       "valid here: seed, range_std, depth_std, attitude_std, velocity_std, rate_std)"},
      {"vehicle: {type: glider}\ninitial:\n  speed: 0.1\n",
       "4:3: unknown key 'initial.speed' for vehicle.type glider (it is for vehicle.type unicycle, vehicle.type auv, vehicle.type rov, vehicle.type speed_unicycle; "
       "valid here: relative_position, heading, depth, trim_m0, trim_rp1, estimate_offset)"},
      {"vehicle: {type: glider}\nekf:\n  measurement_std: [0.2, 0.02, 0.01]\n",
       "4:3: unknown key 'ekf.measurement_std' for vehicle.type glider (it is for vehicle.type unicycle, vehicle.type auv, vehicle.type rov, vehicle.type speed_unicycle; "
       "valid here: process_std, initial_std, range_std)"},
      {"vehicle: {type: glider}\ncontroller:\n  one_step_mpc: {turn_rate_grid: 3}\n",
       "4:3: unknown key 'controller.one_step_mpc' for vehicle.type glider (it is for vehicle.type unicycle, vehicle.type auv, vehicle.type rov; "
       "valid here: nominal, backstepping, observability_mpc)"},
      {"vehicle: {type: glider, accel_max: 1}\n", "2:25: unknown key 'vehicle.accel_max' for vehicle.type glider "
                                                   "(it is for vehicle.type unicycle, vehicle.type auv; valid here: type, g, rho, mass,"},
      {"vehicle: {type: glider}\nnoise:\n  depht_std: 0.02\n",
       "4:3: unknown key 'noise.depht_std' for vehicle.type glider (did you mean 'depth_std'?)"},
      {"initial:\n  trim_m0: 0.03\n", "3:3: unknown key 'initial.trim_m0' for vehicle.type unicycle (it is for "
                                        "vehicle.type glider; valid here: relative_position, heading, speed, estimate_offset)"},
      {"controller:\n  backstepping: {k_o: 1}\n",
       "3:3: unknown key 'controller.backstepping' for vehicle.type unicycle (it is for vehicle.type glider; "
       "valid here: nominal, one_step_mpc, observability_mpc)"},
      {"vehicle:\n  actuators: {slew_limits: true}\n",
       "3:3: unknown key 'vehicle.actuators' for vehicle.type unicycle (it is for vehicle.type glider; "
       "valid here: type, speed_max, turn_rate_max, accel_max)"},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const auto [path, message] = one_problem(dir, "schema_version: 1\n" + c.yaml);
    CHECK_THAT(message, StartsWith(path + ":" + c.expected));
  }
}

TEST_CASE("the nominal controller must be one of the vehicle's", "[io]") {
  TempDir dir;
  {
    const auto [path, message] =
        one_problem(dir, "schema_version: 1\nvehicle: {type: glider}\ncontroller:\n  nominal: one_step_mpc\n");
    CHECK(message == path + ":4:12: controller.nominal: expected a nominal controller of vehicle.type glider "
                            "('backstepping', 'observability_mpc'), got 'one_step_mpc'");
  }
  {
    const auto [path, message] = one_problem(dir, "schema_version: 1\ncontroller:\n  nominal: backstepping\n");
    CHECK(message == path + ":3:12: controller.nominal: expected a nominal controller of vehicle.type unicycle "
                            "('one_step_mpc', 'observability_mpc'), got 'backstepping'");
  }
  {
    const auto [path, message] =
        one_problem(dir, "schema_version: 1\nvehicle: {type: glider}\ncontroller: {nominal: backsteping}\n");
    CHECK(message == path + ":3:23: controller.nominal: expected one of 'one_step_mpc', 'backstepping', "
                            "'observability_mpc', 'pursuit_circle', got 'backsteping' (did you mean 'backstepping'?)");
  }
}

TEST_CASE("the estimator is a registered one, ekf by default, and written in the resolved YAML", "[io]") {
  TempDir dir;
  const auto [path, message] = one_problem(dir, "schema_version: 1\nestimation:\n  estimator: ukf\n");
  CHECK(message == path + ":3:14: estimation.estimator: expected one of 'ekf', 'target_cv', 'target_singer', got 'ukf' (did you mean 'ekf'?)");
  const Scenario s = load_scenario(dir.write("minimal.yaml", "schema_version: 1\n"));
  CHECK(s.estimator == obs_track::EstimatorKind::ekf);
  CHECK(scenario_to_yaml(s).find("estimation:\n  unknown: tracker\n  estimator: ekf\n") != std::string::npos);
}

TEST_CASE("the unicycle takes both MPC sections whichever nominal controller it uses", "[io]") {
  TempDir dir;
  const std::string both = "schema_version: 1\ncontroller:\n  one_step_mpc: {turn_rate_grid: 11}\n"
                           "  observability_mpc: {horizon: 8, beta: 1, max_evaluations: 50, tolerance: 1e-6}\n";
  const std::string path = dir.write("both.yaml", both);
  const Scenario one_step = load_scenario(path);
  CHECK(one_step.nominal == obs_track::NominalKind::one_step_mpc);
  CHECK(one_step.nominals.of<obs_track::OneStepMpcParams>().turn_rate_grid == 11);
  CHECK(one_step.nominals.of<obs_track::ObservabilityMpcParams>().horizon == 8);
  CHECK(one_step.nominals.of<obs_track::ObservabilityMpcParams>().beta == 1.0);
  CHECK(one_step.nominals.of<obs_track::ObservabilityMpcParams>().max_evaluations == 50);
  CHECK(one_step.nominals.of<obs_track::ObservabilityMpcParams>().tolerance == 1e-6);
  const Scenario optimise = load_scenario(path, {"controller.nominal=observability_mpc"});
  CHECK(optimise.nominal == obs_track::NominalKind::observability_mpc);
  CHECK(optimise.nominals.of<obs_track::OneStepMpcParams>().turn_rate_grid == 11);
  CHECK(optimise.nominals.of<obs_track::ObservabilityMpcParams>().horizon == 8);
  // The ends of the ranges are valid.
  CHECK(validate_scenario(path, {"controller.observability_mpc={horizon: 1, beta: 0, max_evaluations: 1}"}).empty());
  CHECK(validate_scenario(path, {"controller.observability_mpc.horizon=50"}).empty());
}

TEST_CASE("glider values out of range name the key path and its position", "[io]") {
  TempDir dir;
  struct Case {
    std::string yaml;  // after "schema_version: 1\nvehicle:\n  type: glider\n"
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"  movable_mass: -0.8\n", "4:17: vehicle.movable_mass: expected a number > 0, got '-0.8'"},
      {"  mass: [3.88, -9.9, 5.32]\n", "4:16: vehicle.mass[1]: expected a number > 0, got '-9.9'"},
      {"  inertia: [0.8, 0.05]\n", "4:12: vehicle.inertia: expected a list of 3 numbers > 0, got a list of 2 items"},
      {"  rate_damping: [0, -1, 0]\n", "4:21: vehicle.rate_damping[1]: expected a number >= 0, got '-1'"},
      {"  rho: 0\n", "4:8: vehicle.rho: expected a number > 0, got '0'"},
      {"  cd_alpha: .inf\n", "4:13: vehicle.cd_alpha: expected a finite number, got '.inf'"},
      {"  delta_max: 0\n", "4:14: vehicle.delta_max: expected a number > 0, got '0'"},
      {"  lift_cos_alpha: yes\n", "4:19: vehicle.lift_cos_alpha: expected true or false, got 'yes'"},
      {"  lift_cos_alpha: 'true'\n", "4:19: vehicle.lift_cos_alpha: expected true or false, got the quoted text 'true'"},
      {"  actuators:\n    pump_rate: 0\n", "5:16: vehicle.actuators.pump_rate: expected a number > 0, got '0'"},
      {"  actuators:\n    tail_rate: -1.0\n", "5:16: vehicle.actuators.tail_rate: expected a number > 0, got '-1.0'"},
      {"  actuators: {gain: 0}\n", "4:21: vehicle.actuators.gain: expected a number > 0, got '0'"},
      {"  actuators: {slew_limits: on}\n", "4:28: vehicle.actuators.slew_limits: expected true or false, got 'on'"},
      {"  actuators: {slew_limit: true}\n",
       "4:15: unknown key 'vehicle.actuators.slew_limit' (did you mean 'slew_limits'?)"},
      {"  actuators: true\n", "4:14: vehicle.actuators: expected a map, got 'true'"},
      {"target:\n  depth: -1\n", "5:10: target.depth: expected a number >= 0, got '-1'"},
      {"initial:\n  depth: -0.5\n", "5:10: initial.depth: expected a number >= 0, got '-0.5'"},
      {"initial:\n  trim_m0: 0.2\n",
       "5:12: initial.trim_m0: expected a nonzero net buoyancy within +-vehicle.m0_max = 0.1, got '0.2'"},
      {"initial:\n  trim_m0: 0\n",
       "5:12: initial.trim_m0: expected a nonzero net buoyancy within +-vehicle.m0_max = 0.1, got '0'"},
      {"initial:\n  trim_rp1: -0.03\n",
       "5:13: initial.trim_rp1: expected a mass position within +-vehicle.rp1_max = 0.02, got '-0.03'"},
      {"  rp1_max: 0.004\n", "1:1: initial.trim_rp1: expected a mass position within +-vehicle.rp1_max = 0.004, "
                             "got the default 0.005"},
      {"noise:\n  attitude_std: -0.01\n", "5:17: noise.attitude_std: expected a number >= 0, got '-0.01'"},
      {"ekf:\n  initial_std: 0\n", "5:16: ekf.initial_std: expected a number > 0, got '0'"},
      {"ekf:\n  process_std: [0.003, 0.003]\n", "5:16: ekf.process_std: expected a number, got a list of 2 items"},
      {"controller:\n  backstepping:\n    c: -0.1\n", "6:8: controller.backstepping.c: expected a number >= 0, got '-0.1'"},
      {"controller:\n  backstepping:\n    lookahead: 0\n",
       "6:16: controller.backstepping.lookahead: expected a number > 0, got '0'"},
      {"controller:\n  backstepping:\n    depth_top: 3\n    depth_bottom: 2\n",
       "7:19: controller.backstepping.depth_bottom: expected a depth > controller.backstepping.depth_top = 3, got '2'"},
      {"controller:\n  backstepping:\n    depth_top: 5\n",
       "6:16: controller.backstepping.depth_top: expected a depth < controller.backstepping.depth_bottom = 5, got '5'"},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const auto [path, message] = one_problem(dir, "schema_version: 1\nvehicle:\n  type: glider\n" + c.yaml);
    CHECK(message == path + ":" + c.expected);
  }
}

TEST_CASE("booleans are YAML 1.2's true and false only", "[io]") {
  TempDir dir;
  const std::string path = dir.write("bool.yaml", kMinimalGlider);
  const auto set_lift = [](const std::string& value) { return std::vector<std::string>{"vehicle.lift_cos_alpha=" + value}; };
  for (const char* yes : {"true", "True", "TRUE"}) CHECK(obs_track::spec_of<obs_track::GliderPart>(load_scenario(path, set_lift(yes))).vehicle.lift_cos_alpha);
  CHECK_FALSE(obs_track::spec_of<obs_track::GliderPart>(load_scenario(path, set_lift("false"))).vehicle.lift_cos_alpha);
  for (const char* other : {"yes", "on", "1", "y", "tru"}) {
    INFO(other);
    CHECK(validate_scenario(path, set_lift(other)).size() == 1);
  }
}

TEST_CASE("an unknown vehicle type is the only problem reported", "[io]") {
  // Every other section's keys depend on the type, so nothing else can be judged.
  TempDir dir;
  const auto [path, message] =
      one_problem(dir, "schema_version: 1\nvehicle: {type: glidr, wing: 1}\nnoise: {depth_std: 0.1}\ncolour: red\n");
  CHECK(message == path + ":2:17: vehicle.type: expected one of " + quoted_vehicle_kinds() +
                       ", got 'glidr' (did you mean 'glider'?)");
}

// --- defaults, bundled files, round trip ---------------------------------------------------

TEST_CASE("a minimal file gives the built-in defaults, named after the file", "[io]") {
  TempDir dir;
  const std::string path = dir.write("minimal_case.yaml", kMinimal);
  const Scenario loaded = load_scenario(path);
  check_same_fields(loaded, defaults_named("minimal_case"));
  CHECK(loaded.source_path == path);
  CHECK(obs_track::spec_of<obs_track::UnicyclePart>(loaded).vehicle.turn_rate_max == std::numbers::pi / 4.0);
  CHECK(loaded.nominal == obs_track::NominalKind::one_step_mpc);
  CHECK(loaded.nominals.of<obs_track::ObservabilityMpcParams>().horizon == 5);
  CHECK(loaded.nominals.of<obs_track::ObservabilityMpcParams>().beta == 0.3);
  CHECK(loaded.nominals.of<obs_track::ObservabilityMpcParams>().max_evaluations == 200);
  CHECK(loaded.nominals.of<obs_track::ObservabilityMpcParams>().tolerance == 1e-8);
}

TEST_CASE("sections left empty read as all defaults", "[io]") {
  TempDir dir;
  const std::string path = dir.write("empty_sections.yaml", "schema_version: 1\nvehicle:\nfilter: {}\nnoise:\n");
  check_same_fields(load_scenario(path), defaults_named("empty_sections"));
}

TEST_CASE("every vehicle's configs/<vehicle>.yaml is exactly the built-in defaults, with every key written",
          "[io]") {
  using obs_track::VehicleKind;
  for (const VehicleKind vehicle : obs_track::kVehicleKinds) {
    const std::string stem = obs_track::to_string(vehicle);
    INFO(stem);
    const std::string path = source_file("configs/" + stem + ".yaml");
    const Scenario loaded = load_scenario(path);
    check_same_fields(loaded, defaults_named(stem, vehicle));

    // It must name every key that the resolved form writes, so it documents the whole schema.
    std::set<std::string> config_keys, resolved_keys;
    collect_key_paths(YAML::LoadFile(path), "", config_keys);
    collect_key_paths(YAML::Load(scenario_to_yaml(loaded)), "", resolved_keys);
    CHECK(config_keys == resolved_keys);

    // And it is the keys' declarations written out, units, ranges and meanings included
    // (regenerate with scripts/gen-reference.py).
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str() == obs_track::io::default_config(vehicle));
  }
}

TEST_CASE("the bundled Table I and II scenarios load as the paper's four cases of each vehicle", "[io]") {
  using obs_track::FeedbackKind;
  using obs_track::FilterKind;
  using obs_track::VehicleKind;
  struct Case {
    std::string stem;
    FilterKind filter;
    FeedbackKind feedback;
  };
  const std::vector<Case> cases = {{"state_nocbf", FilterKind::none, FeedbackKind::state},
                                   {"output_nocbf", FilterKind::none, FeedbackKind::output},
                                   {"state_cbf", FilterKind::cbf, FeedbackKind::state},
                                   {"output_cbf", FilterKind::cbf, FeedbackKind::output}};
  const std::vector<std::pair<std::string, VehicleKind>> tables = {{"table1", VehicleKind::unicycle},
                                                                   {"table2", VehicleKind::glider}};
  for (const auto& [table, vehicle] : tables) {
    for (const Case& c : cases) {
      INFO(table << "/" << c.stem);
      Scenario expected = defaults_named(table + "/" + c.stem, vehicle);
      expected.filter = c.filter;
      expected.feedback = c.feedback;
      check_same_fields(load_scenario(source_file("scenarios/paper/" + table + "/" + c.stem + ".yaml")), expected);
    }
  }
}

TEST_CASE("the bundled Table III scenarios are the observability MPC and the CBF under output feedback", "[io]") {
  using obs_track::VehicleKind;
  for (const auto& [vehicle, name] : {std::pair{VehicleKind::unicycle, "unicycle"}, std::pair{VehicleKind::glider, "glider"}}) {
    for (const bool optimize : {true, false}) {
      const std::string stem = std::string("table3/") + name + (optimize ? "_optimize" : "_cbf");
      INFO(stem);
      Scenario expected = defaults_named(stem, vehicle);
      if (optimize) expected.nominal = obs_track::NominalKind::observability_mpc;
      expected.filter = optimize ? obs_track::FilterKind::none : obs_track::FilterKind::cbf;
      expected.feedback = obs_track::FeedbackKind::output;
      check_same_fields(load_scenario(source_file("scenarios/paper/" + stem + ".yaml")), expected);
    }
  }
}

TEST_CASE("scenario_to_yaml round-trips every field exactly", "[io]") {
  TempDir dir;
  std::vector<Scenario> originals;
  for (const char* table : {"table1", "table2"}) {
    for (const std::string& stem : kTableStems) {
      originals.push_back(load_scenario(source_file("scenarios/paper/") + table + "/" + stem + ".yaml"));
    }
  }
  // The Gramian score's settings changed: a window longer than any run, 17 digits.
  const std::string minimal = dir.write("scores.yaml", kMinimal);
  originals.push_back(load_scenario(minimal, {"scores={gramian_window: 2147483647, gramian_perturbation: 0.30000000000000004}"}));
  const Scenario& changed_scores = originals.back();
  CHECK(changed_scores.scores.gramian_window == std::numeric_limits<int>::max());
  CHECK(changed_scores.scores.gramian_perturbation == 0.30000000000000004);
  // A glider with every kind of value changed: lists, the boolean, negative coefficients.
  const std::string glider = dir.write("glider.yaml", kMinimalGlider);
  originals.push_back(load_scenario(glider, {"vehicle.mass=[4.1, 10.000000000000002, 5]", "vehicle.lift_cos_alpha=true",
                                             "vehicle.rate_damping=[0.01, 0, 1e-300]", "vehicle.cmy_delta=-0.25",
                                             "vehicle.offset_mass_z=-0.001", "target.depth=2.5",
                                             "vehicle.actuators={slew_limits: true, pump_rate: 0.01, mass_rate: 0.004, "
                                             "tail_rate: 0.7853981633974483, gain: 12.5}",
                                             "initial={depth: 0, trim_m0: -0.03, trim_rp1: -0.005}",
                                             "noise={seed: 42, depth_std: 0, rate_std: 0.001}",
                                             "ekf={process_std: 0, range_std: 0.3}", "controller.backstepping.c=0",
                                             "controller.backstepping.depth_bottom=8.5", "filter.type=cbf"}));
  // Values that need all 17 digits, extremes, and a name YAML would otherwise misread.
  const std::string base = dir.write("tricky.yaml", kMinimal);
  originals.push_back(load_scenario(base, {"name='yes: \"quoted\" \\ # not a comment'", "filter.gamma=0.30000000000000004",
                                           "initial.heading=-1.0471975511965976", "noise.seed=18446744073709551615",
                                           "initial.speed=-0.3", "target.center=[-0.0, 1e-300]",
                                           "integrator={method: bdf, rtol: 1e-12, atol: 5e-324, max_steps: 9223372036854775807}",
                                           "ekf.process_std=[0, 0, 0, 0]", "controller.one_step_mpc.turn_rate_tolerance=0.1"},
                                    obs_track::LimitPolicy::lift));
  // Every barrier key changed.
  originals.push_back(load_scenario(base, {"filter={type: cbf, barriers: {det_op: {enabled: false, margin: 1e-4, soft: true, "
                                           "penalty: 0.5}, inverse_condition: {enabled: true, threshold: 0.30000000000000004, "
                                           "soft: true, penalty: 7}, covariance: {enabled: true, trace_max: 0.003, rate: 2.5, "
                                           "soft: true, penalty: 1e6}, min_range: {enabled: true, distance: 0.45, buffer: 0, "
                                           "estimate_sigmas: 2.5, rate: 0.7, soft: true, penalty: 3}}}"}));
  // The observability MPC with every one of its values changed.
  for (const char* stem : {"unicycle_optimize", "glider_optimize"})
    originals.push_back(load_scenario(source_file("scenarios/paper/table3/") + stem + ".yaml"));
  originals.push_back(load_scenario(base, {"controller={nominal: observability_mpc, observability_mpc: {horizon: 50, "
                                           "beta: 0.30000000000000004, metric: inverse_condition, "
                                           "max_evaluations: 2147483647, tolerance: 1.0000000000000002e-15}}"},
                                    obs_track::LimitPolicy::lift));
  originals.push_back(load_scenario(glider, {"controller={nominal: observability_mpc, observability_mpc: {horizon: 3, "
                                             "beta: 1, metric: inverse_condition, prediction_step: 0.07}}"}));
  // A fault injected for a test is written back too.
  originals.push_back(load_scenario(base, {"fault.nonfinite_derivative_at=12.300000000000001"}));

  for (const Scenario& original : originals) {
    INFO(original.name);
    const std::string yaml = scenario_to_yaml(original);
    CHECK_THAT(yaml, StartsWith("# Resolved by obs_track"));
    const fs::path copy = dir.path() / "resolved.yaml";
    obs_track::io::write_file_atomic(copy, yaml);
    const Scenario reloaded = load_scenario(copy.string(), {}, obs_track::LimitPolicy::lift);
    check_same_fields(reloaded, original);
    CHECK(std::signbit(reloaded.target.as<obs_track::Figure8Params>().center[0]) == std::signbit(original.target.as<obs_track::Figure8Params>().center[0]));
    CHECK(without_comments(scenario_to_yaml(reloaded)) == without_comments(yaml));
  }
  CHECK(originals.back().fault.nonfinite_derivative_at == 12.300000000000001);
  const Scenario& changed_glider_mpc = originals[originals.size() - 2];
  CHECK(changed_glider_mpc.nominal == obs_track::NominalKind::observability_mpc);
  CHECK(changed_glider_mpc.nominals.of<obs_track::ObservabilityMpcParams>().metric == obs_track::ObservabilityMetric::inverse_condition);
  CHECK(changed_glider_mpc.nominals.of<obs_track::ObservabilityMpcParams>().prediction_step == 0.07);
  const Scenario& changed_mpc = originals[originals.size() - 3];
  CHECK(changed_mpc.nominal == obs_track::NominalKind::observability_mpc);
  CHECK(changed_mpc.nominals.of<obs_track::ObservabilityMpcParams>().metric == obs_track::ObservabilityMetric::inverse_condition);
  CHECK(changed_mpc.nominals.of<obs_track::ObservabilityMpcParams>().horizon == 50);
  CHECK(changed_mpc.nominals.of<obs_track::ObservabilityMpcParams>().beta == 0.30000000000000004);
  CHECK(changed_mpc.nominals.of<obs_track::ObservabilityMpcParams>().max_evaluations == std::numeric_limits<int>::max());
  CHECK(changed_mpc.nominals.of<obs_track::ObservabilityMpcParams>().tolerance == 1.0000000000000002e-15);
  const Scenario& changed_barriers = originals[originals.size() - 6];
  CHECK_FALSE(changed_barriers.cbf.barriers.of<obs_track::DetOpBarrierParams>().enabled);
  CHECK(changed_barriers.cbf.barriers.of<obs_track::MinRangeBarrierParams>().estimate_sigmas == 2.5);
  CHECK(changed_barriers.cbf.barriers.of<obs_track::InverseConditionBarrierParams>().threshold == 0.30000000000000004);
  const Scenario& changed_glider = originals[originals.size() - 8];
  CHECK(obs_track::spec_of<obs_track::GliderPart>(changed_glider).vehicle.lift_cos_alpha);
  CHECK(obs_track::spec_of<obs_track::GliderPart>(changed_glider).vehicle.mass == std::array{4.1, 10.000000000000002, 5.0});
  CHECK(obs_track::spec_of<obs_track::GliderPart>(changed_glider).ekf.range_std == 0.3);
  CHECK(obs_track::spec_of<obs_track::GliderPart>(changed_glider).vehicle.actuators.slew_limits);
  CHECK(obs_track::spec_of<obs_track::GliderPart>(changed_glider).vehicle.actuators.tail_rate == std::numbers::pi / 4.0);
  const Scenario& tricky = originals[originals.size() - 7];
  CHECK(tricky.name == "yes: \"quoted\" \\ # not a comment");
  CHECK(tricky.integrator.atol == std::numeric_limits<double>::denorm_min());
}

TEST_CASE("the resolved YAML writes only the keys of the scenario's vehicle", "[io]") {
  const std::string glider = scenario_to_yaml(defaults_named("g", obs_track::VehicleKind::glider));
  CHECK_THAT(glider, Contains("  type: glider\n  g: 9.8\n"));
  CHECK_THAT(glider, Contains("  lift_cos_alpha: false\n"));
  CHECK_THAT(glider, Contains("  delta_max: 0.7853981633974483\n  actuators:\n    slew_limits: false\n"
                              "    pump_rate: 0.008\n    mass_rate: 0.005\n    tail_rate: 1.0471975511965976\n"
                              "    gain: 9.0\n"));
  CHECK_THAT(glider, Contains("  nominal: backstepping\n  backstepping:\n    k_o: 1.0\n"));
  CHECK_THAT(glider, Contains("  process_std: 0.003\n  initial_std: 0.5\n  range_std: 0.2\n"));
  CHECK_THAT(glider, Contains("  gamma: 0.5\n"));
  CHECK_THAT(glider, Contains("  observability_mpc:\n    horizon: 5\n    beta: 0.3\n    metric: barrier\n"
                              "    max_evaluations: 200\n    tolerance: 1e-08\n    method: fast\n"
                              "    prediction_step: 0.05\n"));
  for (const char* key : {"speed_max", "speed:", "heading_std", "measurement_std", "one_step_mpc"}) {
    CHECK_THAT(glider, !Contains(key));
  }
  const std::string unicycle = scenario_to_yaml(defaults_named("u"));
  for (const char* key : {"movable_mass", "actuators", "trim_m0", "depth_std", "backstepping", "range_std: 0.2\n  depth",
                          "prediction_step"}) {
    CHECK_THAT(unicycle, !Contains(key));
  }
  CHECK_THAT(unicycle, Contains("  center: [0.0, 0.0]\n  depth: 0.0\n"));
  for (const std::string& yaml : {unicycle, glider})
    CHECK_THAT(yaml, Contains("  max_steps: 20000\nscores:\n  gramian_window: 10\n  gramian_perturbation: 0.01\n"));
  CHECK_THAT(unicycle, Contains("  nominal: one_step_mpc\n  one_step_mpc:\n    turn_rate_grid: 41\n"
                                "    turn_rate_tolerance: 1e-09\n    turn_rate_search: brent\n  observability_mpc:\n    horizon: 5\n"
                                "    beta: 0.3\n    metric: barrier\n    max_evaluations: 200\n    tolerance: 1e-08\n"));
}

TEST_CASE("the resolved YAML writes doubles in their shortest round-trip form", "[io]") {
  const std::string yaml = scenario_to_yaml(defaults_named("digits"));
  CHECK_THAT(yaml, Contains("  dt: 0.2\n"));
  CHECK_THAT(yaml, Contains("  turn_rate_max: 0.7853981633974483\n"));
  CHECK_THAT(yaml, Contains("  duration: 250.0\n"));
  CHECK_THAT(yaml, Contains("  seed: 1\n"));
  CHECK_THAT(yaml, Contains("  max_steps: 20000\n"));
  CHECK_THAT(yaml, Contains("name: \"digits\"\n"));
}

// --- helpers -----------------------------------------------------------------------------------

TEST_CASE("edit distance and suggestions", "[io]") {
  using obs_track::io::closest_match;
  using obs_track::io::edit_distance;
  CHECK(edit_distance("gama", "gamma") == 1);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
  const std::vector<std::string> keys = {"type", "gamma"};
  CHECK(closest_match("gama", keys) == std::optional<std::string>("gamma"));
  CHECK(closest_match("tpye", keys) == std::optional<std::string>("type"));
  CHECK(closest_match("GAMMA", keys) == std::optional<std::string>("gamma"));
  CHECK_FALSE(closest_match("colour", keys).has_value());
}

TEST_CASE("write_file_atomic replaces the file and leaves no temporary behind", "[io]") {
  TempDir dir;
  const fs::path target = dir.path() / "out.csv";
  obs_track::io::write_file_atomic(target, "first\n");
  obs_track::io::write_file_atomic(target, "second\n");
  std::ifstream in(target, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == "second\n");
  std::vector<fs::path> entries(fs::directory_iterator(dir.path()), fs::directory_iterator{});
  CHECK(entries == std::vector<fs::path>{target});
}

TEST_CASE("write_file_atomic fails with the path named, and cleans up", "[io]") {
  TempDir dir;
  const fs::path missing = dir.path() / "no_such_dir" / "out.csv";
  CHECK_THROWS_WITH(obs_track::io::write_file_atomic(missing, "x"), StartsWith("cannot write '" + missing.string() + "'"));

  // The target is a directory: refused before any temporary is made.
  const fs::path blocked = dir.path() / "blocked";
  fs::create_directories(blocked / "inside");
  CHECK_THROWS_WITH(obs_track::io::write_file_atomic(blocked, "x"), StartsWith("cannot write '" + blocked.string() + "'"));
  std::vector<fs::path> entries(fs::directory_iterator(dir.path()), fs::directory_iterator{});
  CHECK(entries == std::vector<fs::path>{blocked});
}

TEST_CASE("write_all_synced reports a full device at the failing write", "[io][faults]") {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  CHECK_THROWS_WITH(obs_track::io::write_all_synced(fd, std::string(10000, 'x'), "out.csv"),
                    "cannot write 'out.csv': write failed (No space left on device)");
  ::close(fd);
}

TEST_CASE("write_file_atomic never replaces a device, even as root", "[io][faults]") {
  CHECK_THROWS_WITH(obs_track::io::write_file_atomic("/dev/full", "x"),
                    "cannot write '/dev/full': it exists and is not a regular file (only regular files are replaced)");
  CHECK(fs::is_character_file("/dev/full"));
}

TEST_CASE("a stray ',' is a located syntax error, not a hang (yaml-cpp 0.7's LoadAll loops on it)", "[io][fuzz]") {
  TempDir dir;
  for (const std::string& text : {std::string(", a: b\n"), std::string("schema_version: 1\n---\n,\n")}) {
    INFO(text);
    const auto [path, message] = one_problem(dir, text);
    CHECK_THAT(message, Contains("YAML syntax error: unexpected ','"));
  }
  const auto [path, message] = one_problem(dir, "# comment\n, x\n");
  CHECK(message == path + ":2:1: YAML syntax error: unexpected ','");
}

TEST_CASE("one problem per key: a value the reader refused gets no second line from the checks after reading", "[io]") {
  TempDir dir;
  const std::string head = "schema_version: 1\ntarget:\n  type: recorded\n";
  {
    const auto [path, message] = one_problem(dir, head + "  file:\n");
    CHECK(message == path + ":4:3: target.file: expected text, got nothing");
  }
  {
    const auto [path, message] = one_problem(dir, head + "  file: [a, b]\n");
    CHECK(message == path + ":4:9: target.file: expected text, got a list of 2 items");
  }
  {
    const auto [path, message] = one_problem(dir, head + "  file: ''\n");
    CHECK(message == path + ":4:9: target.file: expected the path of a track file, a CSV of t,x,y[,z], got an empty value");
  }
  {
    const auto [path, message] = one_problem(dir, head);
    CHECK(message == path + ":2:1: target.file: missing (a recorded target needs its track file, a CSV of t,x,y[,z])");
  }
  {
    // Through --set too: the reader's refusal is the one line.
    const auto [path, message] = one_problem(dir, head + "  file: x.csv\n", {"target.file=[a, b]"});
    CHECK(message.find("target.file: expected text") != std::string::npos);
  }
}
