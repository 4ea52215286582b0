#include "obs_track/control/one_step_mpc_params.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/vehicles/vehicle_registry.hpp"
#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/control/barriers/barrier_registry.hpp"
#include "obs_track/io/scenario_schema.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "obs_track/io/cross_key_checks.hpp"
#include "obs_track/io/key_reader.hpp"
#include "obs_track/math/sha256.hpp"
#include "obs_track/scenario/scenario_keys.hpp"

// The keys themselves, their types, ranges and defaults are declared once beside their parts
// (scenario/scenario_keys.hpp says where); this file reads them through io::KeyReader and then
// runs the checks that span several keys, and the work limits of scenario_limits.hpp.

namespace obs_track::io {
namespace {

std::string short_number(double value) { return CrossKeyChecks::number(value); }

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

// --- the vehicle type comes first: every other section's keys and defaults depend on it.

std::string vehicle_setting(VehicleKind vehicle) { return std::string("vehicle.type ") + to_string(vehicle); }

// Collects the key names each section declares, by dotted section path ("" for the top level).
struct KeyNames {
  std::string path;
  std::map<std::string, std::vector<std::string>>* out;

  void add(const char* key) { (*out)[path].emplace_back(key); }
  template <class... Rest>
  void real(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void reals(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void optional_real(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void integer(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void boolean(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void text(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void points(const char* key, Rest&&...) { add(key); }
  template <class... Rest>
  void choice(const char* key, Rest&&...) { add(key); }
  template <class Enum, class Allowed, class F>
  void variant(const char* key, Enum&, const Allowed&, const char*, F&& declare) {
    add(key);
    declare(*this);
  }
  template <class F>
  void section(const char* key, const char*, F&& declare) {
    add(key);
    KeyNames sub{path.empty() ? std::string(key) : path + "." + key, out};
    declare(sub);
  }
};

// Each section whose keys differ between vehicles is told so, so that an unknown key says which
// vehicle it was judged for, and a key of another vehicle says that it is one.
using SectionKeys = std::map<VehicleKind, std::map<std::string, std::vector<std::string>>>;

// Per vehicle, each section's keys: the declarations over the vehicle's defaults, collected once.
const SectionKeys& section_keys() {
  static const SectionKeys keys = [] {
    SectionKeys out;
    for (VehicleKind kind : kVehicleKinds) {
      Scenario defaults = default_scenario(kind);
      KeyNames names{"", &out[kind]};
      declare_scenario_keys(names, defaults);
    }
    return out;
  }();
  return keys;
}

class VehicleDependence : public SectionDependence {
 public:
  explicit VehicleDependence(VehicleKind vehicle) : vehicle_(vehicle), keys_(section_keys()) {}
  void apply(MapReader& section) const override {
    const std::vector<std::string>& mine = keys_of(vehicle_, section.path());
    std::vector<MapReader::KeysUnder> others;
    bool differ = false;
    for (VehicleKind other : kVehicleKinds) {
      if (other == vehicle_) continue;
      others.push_back({vehicle_setting(other), keys_of(other, section.path())});
      // A section the other vehicle does not have at all is judged by its parent's keys.
      differ = differ || (has_section(other, section.path()) && others.back().keys != mine);
    }
    if (differ) section.keys_depend_on(vehicle_setting(vehicle_), std::move(others));
  }

 private:
  bool has_section(VehicleKind kind, const std::string& path) const { return keys_.at(kind).count(path) != 0; }
  const std::vector<std::string>& keys_of(VehicleKind kind, const std::string& path) const {
    static const std::vector<std::string> none;
    const auto& sections = keys_.at(kind);
    const auto it = sections.find(path);
    return it == sections.end() ? none : it->second;
  }
  VehicleKind vehicle_;
  const SectionKeys& keys_;
};

// The defaults of every other section depend on the vehicle: start again from its defaults,
// keeping the name and where the scenario came from.
void start_from_defaults(Scenario& scenario, VehicleKind vehicle) {
  Scenario fresh = default_scenario(vehicle);
  fresh.name = std::move(scenario.name);
  fresh.source_path = std::move(scenario.source_path);
  fresh.source_sha256 = std::move(scenario.source_sha256);
  scenario = std::move(fresh);
}

// Read before every other section. False when the type is not known (after reporting): then
// the rest cannot be judged.
bool read_vehicle_type(MapReader& root, Scenario& scenario) {
  std::optional<MapReader> vehicle = root.section("vehicle");
  if (!vehicle) return false;
  VehicleKind type = kVehicleKinds.front();
  if (!vehicle->choice("type", type, kVehicleKinds)) {
    vehicle->accept_all_keys();
    vehicle->finish();
    return false;
  }
  start_from_defaults(scenario, type);
  return true;
}

// --- checks after reading: those spanning several keys, and the work limits.

// Unless --force lifted the limits, reports `key` when `amount` (what it asks for, described by
// `what`) exceeds `limit` of scenario_limits.hpp, saying the limit, why it exists and how to lift it.
void check_limit(const CrossKeyChecks& c, std::string_view section, std::string_view key, double amount, double limit,
                 const std::string& what, const std::string& why) {
  if (!c.root().limits_enforced() || amount <= limit) return;
  c.report(section, key,
           c.path_of(section, key) + ": " + what + " is above the limit of " + short_number(limit) + " (" + why +
               "); pass --force to lift the limits");
}

// The directory a scenario's relative paths are resolved against: the scenario file's.
std::filesystem::path scenario_directory(const Scenario& scenario) {
  return std::filesystem::path(scenario.source_path).parent_path();
}

// A recorded track's file is read with the scenario, so that `validate` judges it too.
void load_recorded_track(const CrossKeyChecks& c, Scenario& scenario) {
  RecordedTrackParams& p = scenario.target.as<RecordedTrackParams>();
  if (!c.readable("target")) return;
  if (p.file.empty()) {
    c.report("target", "file",
             c.has("target", "file") ? "target.file: expected the path of a track file, a CSV of t,x,y[,z], got an empty value"
                                     : "target.file: missing (a recorded target needs its track file, a CSV of t,x,y[,z])");
    return;
  }
  if (!p.file_sha256.empty() && !is_sha256_hex(p.file_sha256)) {
    c.report("target", "file_sha256",
             "target.file_sha256: expected 64 lowercase hex digits (the file's SHA-256, as `sha256sum` prints), got '" +
                 p.file_sha256.substr(0, 80) + "'");
    return;
  }
  const std::filesystem::path file(p.file);
  p.resolved = (file.is_absolute() ? file : scenario_directory(scenario) / file).lexically_normal().string();
  auto track = std::make_shared<TrackData>();
  if (const std::optional<TrackProblem> problem = load_track(p.resolved, *track)) {
    const std::string where = problem->line ? p.resolved + ":" + std::to_string(problem->line) : p.resolved;
    c.report("target", "file", "target.file: " + where + ": " + problem->message);
    return;
  }
  // A record names the content it ran on: another content is another run, never this one's.
  if (!p.file_sha256.empty() && p.file_sha256 != track->sha256) {
    c.report("target", "file_sha256",
             "target.file_sha256: " + p.resolved + " has SHA-256 " + track->sha256 + ", not the " + p.file_sha256 +
                 " given (the file changed since the scenario was written; give its new hash, or none to accept any)");
    return;
  }
  p.track = std::move(track);
}

void check_target(const CrossKeyChecks& c, Scenario& scenario) {
  if (scenario.target.type == TargetKind::recorded) {
    load_recorded_track(c, scenario);  // the one path whose parameters name a file
    return;
  }
  const PathProblem problem =
      visit_target_params(scenario.target, [](const auto& params) { return path_problem(params); });
  if (problem.key.empty()) return;
  if (std::optional<MapReader> target = c.section("target")) target->report_expected(problem.key, problem.expected);
}

// A recorded track must cover the run: from t <= 0 to t >= simulation.duration.
void check_track_covers_run(const CrossKeyChecks& c, const Scenario& scenario) {
  if (scenario.target.type != TargetKind::recorded) return;
  const RecordedTrackParams& p = scenario.target.as<RecordedTrackParams>();
  if (!p.track) return;
  const double first = p.track->t.front(), last = p.track->t.back();
  const double duration = scenario.simulation.duration;
  if (first <= 0.0 && last >= duration) return;
  c.report("target", "file",
           "target.file: " + p.resolved + ": the track covers t = " + short_number(first) + " to " + short_number(last) +
               " s, the run t = 0 to " + short_number(duration) + " s (simulation.duration)");
}

// "'one_step_mpc', 'observability_mpc'": a part's list (its nominal controllers or estimators), as
// a choice() message lists them.
template <class Kind, std::size_t N>
std::string listed_names(const std::array<Kind, N>& kinds) {
  std::string names;
  for (Kind kind : kinds) names += (names.empty() ? "'" : ", '") + std::string(to_string(kind)) + "'";
  return names;
}

// The first registered estimator of a side of the problem.
EstimatorKind first_estimator_of(EstimationUnknown unknown) {
  for (EstimatorKind kind : kEstimatorKinds)
    if (unknown_of(kind) == unknown) return kind;
  return kEstimatorKinds.front();
}

template <class Part>
void check_estimator(const CrossKeyChecks& c, Scenario& s) {
  // estimation.unknown picks the side; an estimator the file does not name is that side's first.
  if (unknown_of(s.estimator) != s.unknown) {
    if (!c.has("estimation", "estimator")) {
      s.estimator = first_estimator_of(s.unknown);
    } else if (std::optional<MapReader> estimation = c.section("estimation")) {
      std::string names;
      for (EstimatorKind kind : kEstimatorKinds)
        if (unknown_of(kind) == s.unknown) names += (names.empty() ? "'" : ", '") + std::string(to_string(kind)) + "'";
      estimation->report_expected("estimator", std::string("an estimator of the ") + to_string(s.unknown) +
                                                   " (estimation.unknown: " + to_string(s.unknown) + "): " + names);
      return;
    }
  }
  // An estimator of the target needs of the vehicle only its range: every vehicle has it.
  if (unknown_of(s.estimator) == EstimationUnknown::target) return;
  if (Part::estimates(s.estimator)) return;
  if (std::optional<MapReader> estimation = c.section("estimation"))
    estimation->report_expected("estimator", "an estimator of " + vehicle_setting(s.vehicle) + " (" +
                                                 listed_names(Part::estimators) + ")");
}

template <class Part>
void check_controller(const CrossKeyChecks& c, const Scenario& s) {
  if (!Part::drives(s.nominal)) {
    if (std::optional<MapReader> controller = c.section("controller")) {
      controller->report_expected("nominal", "a nominal controller of " + vehicle_setting(s.vehicle) + " (" +
                                                 listed_names(Part::nominals) + ")");
    }
  }
  const char* one_step = "controller.one_step_mpc";
  check_limit(c, one_step, "turn_rate_grid", s.nominals.of<OneStepMpcParams>().turn_rate_grid, limits::kMaxTurnRateGrid,
              std::to_string(s.nominals.of<OneStepMpcParams>().turn_rate_grid) + " grid points", "each is evaluated at every sample");
  const ObservabilityMpcParams& mpc = s.nominals.of<ObservabilityMpcParams>();
  const char* omp = "controller.observability_mpc";
  check_limit(c, omp, "horizon", mpc.horizon, limits::kMaxObservabilityHorizon,
              "a horizon of " + std::to_string(mpc.horizon) + " steps",
              "an SLSQP problem in N (glider) or 2 N (unicycle) inputs is solved at every sample");
  check_limit(c, omp, "max_evaluations", mpc.max_evaluations, limits::kMaxOptimizerEvaluations,
              std::to_string(mpc.max_evaluations) + " evaluations", "per sample");
  if (Part::integrated_prediction) {
    check_limit(c, omp, "prediction_step", 1.0 / mpc.prediction_step, limits::kMaxPredictionStepsPerSecond,
                short_number(1.0 / mpc.prediction_step) + " RK4 steps per second",
                "the glider's prediction runs about 20 times per sample over the whole horizon");
  }
}

// A barrier that needs what the vehicle (or its estimator) does not offer is refused at its
// `enabled` key, before a run could start and fail on its first sample.
template <class Part>
void check_barrier_needs(const CrossKeyChecks& c, const Scenario& s) {
  if (s.filter != FilterKind::cbf) return;
  // An estimator of the target has no covariance model (the covariance barrier's need).
  VehicleCapabilities capabilities = Part::capabilities;
  if (unknown_of(s.estimator) == EstimationUnknown::target) capabilities.covariance_model = false;
  for (BarrierKind kind : unsupported_barriers(capabilities, s.cbf.barriers)) {
    const VehicleCapability need =
        missing(capabilities, needs_of(kind));
    // The covariance model is the estimator's: an estimator of the target has none.
    const std::string who = need == VehicleCapability::covariance_model && Part::capabilities.covariance_model
                                ? std::string("estimator ") + to_string(s.estimator)
                                : std::string("vehicle ") + to_string(s.vehicle);
    const std::string section = std::string("filter.barriers.") + to_string(kind);
    c.report(section, "enabled",
             section + ".enabled: " + who + " has no " + describe(need) + ", which barrier " + to_string(kind) +
                 " needs: expected false");
  }
}

// The safety barriers' bounds must leave a band to be in: an upper bound's buffer inside its
// distance, and every enabled lower bound (distance + buffer) below every enabled upper bound
// (distance - buffer). An empty band would make every sample infeasible.
void check_range_bounds(const CrossKeyChecks& c, const Scenario& s) {
  if (s.filter != FilterKind::cbf) return;
  double lower = 0.0, upper = std::numeric_limits<double>::infinity();
  std::string lower_name, upper_name;
  for (const DistanceBound& p : enabled_distance_bounds(s.cbf.barriers)) {
    const std::string section = std::string("filter.barriers.") + to_string(p.kind);
    if (p.bound == RangeBound::lower) {
      if (p.distance + p.buffer > lower) {
        lower = p.distance + p.buffer;
        lower_name = section;
      }
    } else {
      c.expect(section, "buffer", p.buffer, p.buffer < p.distance,
               "a buffer below " + section + ".distance = " + CrossKeyChecks::number(p.distance));
      if (p.distance - p.buffer < upper) {
        upper = p.distance - p.buffer;
        upper_name = section;
      }
    }
  }
  if (!lower_name.empty() && !upper_name.empty() && !(lower < upper))
    c.report(upper_name, "distance",
             upper_name + ".distance: expected its distance - buffer = " + CrossKeyChecks::number(upper) + " above " +
                 lower_name + "'s distance + buffer = " + CrossKeyChecks::number(lower) +
                 " (no range could satisfy both bounds)");
}

void check_filter(const CrossKeyChecks& c, const Scenario& s) {
  if (s.filter == FilterKind::cbf && !any_enabled(s.cbf.barriers))
    c.report("filter", "barriers", "filter.barriers: expected at least one barrier enabled with filter.type cbf, got none");
  // The backup_set rollout: a step within the horizon and at most 10000 steps per rollout (it
  // runs 7 to 11 times per sample).
  const BackupSetBarrierParams& backup = s.cbf.barriers.of<BackupSetBarrierPart>();
  c.expect("filter.barriers.backup_set", "step", backup.step, backup.step <= backup.horizon,
           "a rollout step at most filter.barriers.backup_set.horizon = " + CrossKeyChecks::number(backup.horizon));
  c.expect("filter.barriers.backup_set", "horizon", backup.horizon, backup.horizon / backup.step <= 10000.0,
           "at most 10000 rollout steps of filter.barriers.backup_set.step = " + CrossKeyChecks::number(backup.step));
  // The sampled condition holds the law over each sample: a whole number of rollout steps.
  if (backup.condition == BackupCondition::sampled) {
    const double steps = s.simulation.dt / backup.step;
    c.expect("filter.barriers.backup_set", "step", backup.step,
             std::abs(steps - std::round(steps)) <= 1e-9 * std::max(1.0, steps) && std::round(steps) >= 1.0,
             "with condition sampled, a whole fraction of simulation.dt = " + CrossKeyChecks::number(s.simulation.dt));
  }
  const CbfSolverParams& solver = s.cbf.solver;
  check_limit(c, "filter.solver", "grid", solver.grid, limits::kMaxFilterGrid,
              std::to_string(solver.grid) + " grid intervals", "an exact QP is solved at each grid point of an active sample");
  check_limit(c, "filter.solver", "max_evaluations", solver.max_evaluations, limits::kMaxOptimizerEvaluations,
              std::to_string(solver.max_evaluations) + " evaluations", "per SLSQP polish");
}

// The run samples at t = 0, dt, ..., duration, so duration must be a whole number of steps.
void check_simulation(const CrossKeyChecks& c, const SimulationParams& params) {
  std::optional<MapReader> simulation = c.section("simulation");
  if (!simulation) return;
  const double steps = params.duration / params.dt;
  const double whole = std::round(steps);
  if (!(whole >= 1.0 && std::abs(params.duration - whole * params.dt) <= 1e-9 * params.duration)) {
    const std::string count = " (" + short_number(steps) + " steps)";
    if (simulation->has("duration")) {
      simulation->report_expected("duration", "a whole multiple of simulation.dt = " + short_number(params.dt) + count);
    } else {
      simulation->report_expected("dt", "a divisor of simulation.duration = " + short_number(params.duration) + count);
    }
  }
  const double samples = std::floor(params.duration / params.dt) + 1.0;
  check_limit(c, "simulation", simulation->has("duration") || !simulation->has("dt") ? "duration" : "dt", samples,
              limits::kMaxSamplesPerRun,
              short_number(samples) + " samples (duration " + short_number(params.duration) + " s / dt " +
                  short_number(params.dt) + " s)",
              "samples per run: about 0.4 GB of timeseries per million samples");
}

// A link (ranging, target_link) counts samples: its period and first ping are whole numbers of dt,
// the first ping comes before the run ends, the pings keep their order, a delay ends within the
// run, and a bursty loss rate has bursts long enough for it.
void check_link(const CrossKeyChecks& c, const Scenario& s, const char* name, const RangingParams& p) {
  std::optional<MapReader> ranging = c.section(name);
  if (!ranging) return;
  const double dt = s.simulation.dt;
  auto whole = [&](double v) { return std::abs(v - std::round(v / dt) * dt) <= 1e-9 * std::max(1.0, v); };
  if (p.period > 0.0 && (!whole(p.period) || std::round(p.period / dt) < 1.0))
    ranging->report_expected("period", "a whole multiple of simulation.dt = " + short_number(dt) + " (" +
                                           short_number(p.period / dt) + " samples), or 0 for every sample");
  if (!whole(p.first_ping))
    ranging->report_expected("first_ping", "a whole multiple of simulation.dt = " + short_number(dt) + " (" +
                                               short_number(p.first_ping / dt) + " samples)");
  else if (p.first_ping > s.simulation.duration)
    ranging->report_expected("first_ping", "a time within the run (simulation.duration = " +
                                               short_number(s.simulation.duration) + " s)");
  // The pings stay in order: each within half a period of its slot.
  const double every = p.period > 0.0 ? std::round(p.period / dt) : 1.0;
  if (p.jitter > 0.0 && !(2.0 * std::round(p.jitter / dt) < every))
    ranging->report_expected("jitter", std::string("less than half of ") + name + ".period = " + short_number(p.period) +
                                           " s (each ping within half a period of its slot; 0 with no period)");
  if (p.delay + p.delay_spread >= s.simulation.duration)
    ranging->report_expected(ranging->has("delay") ? "delay" : "delay_spread",
                             "a delay (delay + delay_spread = " + short_number(p.delay + p.delay_spread) +
                                 " s) shorter than the run (simulation.duration = " + short_number(s.simulation.duration) +
                                 " s)");
  // Gilbert-Elliott: entering a burst with probability p / (L (1 - p)) needs L >= p / (1 - p).
  if (p.dropout_model == DropoutModel::bursty && p.dropout > 0.0 && p.dropout < 1.0 &&
      p.dropout / (p.burst_length * (1.0 - p.dropout)) > 1.0)
    ranging->report_expected("burst_length", "at least dropout / (1 - dropout) = " +
                                                 short_number(p.dropout / (1.0 - p.dropout)) +
                                                 " pings (a loss rate that high needs longer bursts)");
}

// The ranges' link and the communicated target's; the target is communicated only when it is not
// the unknown.
void check_ranging(const CrossKeyChecks& c, const Scenario& s) {
  check_link(c, s, "ranging", s.ranging);
  check_link(c, s, "target_link", as_ranging(s.target_link));
  // A link that changes what the tracker knows (the defaults, as a resolved file writes them, do not).
  const TargetLinkParams& t = s.target_link;
  const char* changed = t.period != 0.0 ? "period" : t.dropout != 0.0 ? "dropout" : t.delay != 0.0 ? "delay" : nullptr;
  if (s.unknown == EstimationUnknown::target && changed != nullptr)
    if (std::optional<MapReader> link = c.section("target_link"))
      link->report_expected(changed, "0 (no target_link setting): with estimation.unknown: target the target is "
                                     "estimated, not communicated");
}

void check_integrator(const CrossKeyChecks& c, const IntegratorParams& params) {
  check_limit(c, "integrator", "max_steps", static_cast<double>(params.max_steps), limits::kMaxIntegratorStepsPerSample,
              std::to_string(params.max_steps) + " steps", "CVODE steps per sample; the cap is what stops a stalled run");
}

// The empirical Gramian sums its window at every sample: samples x min(window, samples) terms
// (a window longer than the run costs what the whole run costs). Only a window the file gives
// is checked against the limit: the default's cost is bounded by the limit on samples.
void check_scores(const CrossKeyChecks& c, const Scenario& scenario) {
  if (!c.has("scores", "gramian_window")) return;
  const ScoreParams& params = scenario.scores;
  const double samples = std::round(scenario.simulation.duration / scenario.simulation.dt) + 1.0;
  const double window = static_cast<double>(params.gramian_window);
  const double terms = samples * (window < samples ? window : samples);
  check_limit(c, "scores", "gramian_window", terms, limits::kMaxGramianTermsPerRun,
              short_number(terms) + " Gramian terms (a window of " + std::to_string(params.gramian_window) +
                  " samples at each of " + short_number(samples) + " samples)",
              "the empirical Gramian score sums its window at every sample, after the run");
}

template <class Part>
void check_scenario(MapReader& root, Scenario& scenario) {
  const CrossKeyChecks c(root);
  check_target(c, scenario);
  Part::check(c, scenario);
  check_estimator<Part>(c, scenario);
  check_controller<Part>(c, scenario);
  check_filter(c, scenario);
  check_barrier_needs<Part>(c, scenario);
  check_range_bounds(c, scenario);
  check_simulation(c, scenario.simulation);
  check_ranging(c, scenario);
  check_integrator(c, scenario.integrator);
  check_scores(c, scenario);
  check_track_covers_run(c, scenario);
}

}  // namespace

void read_scenario(MapReader& root, Scenario& scenario) {
  if (!read_schema_version(root, scenario)) {
    root.accept_all_keys();
    return;
  }
  root.has("name");  // declared before the vehicle, in the order a "valid here" list gives them
  if (!read_vehicle_type(root, scenario)) {
    root.text("name", scenario.name);
    root.accept_all_keys();
    return;
  }
  const VehicleDependence dependence(scenario.vehicle);
  KeyReader keys{root, &dependence, "schema_version"};
  declare_scenario_keys(keys, scenario);
  visit_vehicle(scenario.vehicle, [&]<class Part>(Part) { check_scenario<Part>(root, scenario); });
}

}  // namespace obs_track::io
