#pragma once
// A validated, fully resolved scenario: plain values only, composed of the parameter structs
// that live beside their parts (each with its keys declared once beside it; the whole file's
// layout is scenario/scenario_keys.hpp). The YAML loader (io/) fills it in; everything below
// the loop (sim/) builds its parts from it and never sees YAML.
// Defaults are the paper's unicycle experiment (docs/model/settings.md, "Unicycle").

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "obs_track/control/barriers/barrier_params.hpp"
#include "obs_track/control/glider_backstepping_params.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/control/unicycle_one_step_mpc_params.hpp"
#include "obs_track/estimation/glider_ekf_params.hpp"
#include "obs_track/estimation/unicycle_ekf_params.hpp"
#include "obs_track/scenario/initial_conditions.hpp"
#include "obs_track/sim/fault_injection_params.hpp"
#include "obs_track/sim/integrator_params.hpp"
#include "obs_track/sim/score_params.hpp"
#include "obs_track/sim/simulation_params.hpp"
#include "obs_track/targets/target_paths.hpp"
#include "obs_track/vehicles/auv/auv_params.hpp"
#include "obs_track/vehicles/glider_params.hpp"
#include "obs_track/vehicles/unicycle_params.hpp"

namespace obs_track {

inline constexpr int kScenarioSchemaVersion = 1;

enum class VehicleKind { unicycle, glider, auv };
enum class NominalKind { one_step_mpc, backstepping, observability_mpc };
enum class FilterKind { none, cbf };
enum class FeedbackKind { state, output };
inline constexpr std::array kVehicleKinds{VehicleKind::unicycle, VehicleKind::glider, VehicleKind::auv};
inline constexpr std::array kNominalKinds{NominalKind::one_step_mpc, NominalKind::backstepping,
                                          NominalKind::observability_mpc};
inline constexpr std::array kFilterKinds{FilterKind::none, FilterKind::cbf};
inline constexpr std::array kFeedbackKinds{FeedbackKind::state, FeedbackKind::output};

struct Scenario {
  int schema_version = kScenarioSchemaVersion;
  std::string name;         // free text; defaults to the file's stem
  std::string source_path;  // the path as given on the command line (not written back)

  VehicleKind vehicle = VehicleKind::unicycle;
  UnicycleParams unicycle;
  GliderParams glider;
  GliderInitial glider_initial;
  GliderNoiseParams glider_noise;
  GliderEkfParams glider_ekf;
  BacksteppingParams backstepping;
  AuvSpec auv;  // vehicles/auv/

  TargetSpec target;

  InitialConditions initial;
  NoiseParams noise;
  EkfParams ekf;

  NominalKind nominal = NominalKind::one_step_mpc;
  OneStepMpcParams one_step_mpc;
  ObservabilityMpcParams observability_mpc;

  FilterKind filter = FilterKind::none;
  CbfParams cbf;

  FeedbackKind feedback = FeedbackKind::state;

  SimulationParams simulation;
  IntegratorParams integrator;
  ScoreParams scores;
  FaultInjection fault;
};

// The defaults of a vehicle's scenarios: docs/model/settings.md, "Unicycle" and "Glider"
// (target amplitudes 4 m x 2 m, gamma 0.5, backstepping nominal controller).
Scenario default_scenario(VehicleKind vehicle);

const char* to_string(VehicleKind);
const char* to_string(NominalKind);
const char* to_string(FilterKind);
const char* to_string(FeedbackKind);

}  // namespace obs_track
