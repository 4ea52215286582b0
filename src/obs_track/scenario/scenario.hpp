#pragma once
// A validated, fully resolved scenario: plain values only, composed of the parameter structs
// that live beside their parts (each with its keys declared once beside it; the whole file's
// layout is scenario/scenario_keys.hpp). The YAML loader (io/) fills it in; everything below
// the loop (sim/) builds its parts from it and never sees YAML.
// Defaults are the paper's unicycle experiment (docs/model/settings.md, "Unicycle").

#include <any>
#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/control/barriers/barrier_params.hpp"
#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/estimation/robust_update_params.hpp"
#include "obs_track/scenario/initial_conditions.hpp"
#include "obs_track/sim/fault_injection_params.hpp"
#include "obs_track/sim/integrator_params.hpp"
#include "obs_track/sim/ranging_params.hpp"
#include "obs_track/sim/target_link_params.hpp"
#include "obs_track/sim/score_params.hpp"
#include "obs_track/sim/simulation_params.hpp"
#include "obs_track/sim/team_params.hpp"
#include "obs_track/targets/target_kind.hpp"
#include "obs_track/vehicles/vehicle_kind.hpp"

namespace obs_track {

inline constexpr int kScenarioSchemaVersion = 1;

enum class FilterKind { none, cbf };
enum class FeedbackKind { state, output };
inline constexpr std::array kFilterKinds{FilterKind::none, FilterKind::cbf};
inline constexpr std::array kFeedbackKinds{FeedbackKind::state, FeedbackKind::output};

struct Scenario {
  Scenario();  // the first registered vehicle's defaults: default_scenario(kVehicleKinds.front())

  int schema_version = kScenarioSchemaVersion;
  std::string name;         // free text; defaults to the file's stem
  std::string source_path;  // the path as given on the command line (not written back)
  std::string source_sha256;  // of the file's bytes as read (math/sha256.hpp; written as a comment)

  VehicleKind vehicle = kVehicleKinds.front();
  // The chosen vehicle's Part::Spec (vehicles/vehicle_kind.hpp: spec_of<Part>(scenario)), held
  // type-erased so that this type does not include every part: only the chosen vehicle's is
  // read, written and used, and choosing a vehicle starts from its defaults (default_scenario).
  std::any vehicle_spec;

  TargetSpec target;

  InitialConditions initial;  // the horizontal start every vehicle shares
  NoiseParams noise;          // the seed; each vehicle's stds are in its Spec
  RangingParams ranging;      // when the range reaches the estimator
  TargetLinkParams target_link;  // how the target's position reaches the tracker (the paper's problem)

  EstimationUnknown unknown = EstimationUnknown::tracker;  // estimation.unknown
  EstimatorKind estimator = EstimatorKind::ekf;  // estimation.estimator: one of the vehicle's, or of the target
  EstimatorParams estimators;  // every estimator's parameters: estimators.of<Params>()
  RobustUpdateParams robust;   // the range update's gate and Huber weighting (every estimator)

  NominalKind nominal = NominalKind::one_step_mpc;
  NominalParams nominals;  // every controller's parameters: nominals.of<OneStepMpcParams>()

  FilterKind filter = FilterKind::none;
  CbfParams cbf;

  FeedbackKind feedback = FeedbackKind::state;

  SimulationParams simulation;
  IntegratorParams integrator;
  ScoreParams scores;
  FaultInjection fault;

  // A team (docs/model/teams.md): each tracker's resolved scenario (this one's settings with the
  // tracker's entry over them; its noise.seed is derived from this one's at run time), and the
  // team's own settings. Empty: this scenario is its one tracker, as every scenario without
  // `trackers:` is.
  std::vector<Scenario> trackers;
  TeamParams team;
  bool is_team() const { return !trackers.empty(); }
};

// The defaults of a vehicle's scenarios: the Scenario's own, then its part's `defaults`
// (docs/model/settings.md, "Unicycle" and "Glider").
Scenario default_scenario(VehicleKind vehicle);

const char* to_string(FilterKind);
const char* to_string(FeedbackKind);

}  // namespace obs_track
