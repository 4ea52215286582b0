#pragma once
// A validated, fully resolved scenario: plain values only. The YAML loader (io/) fills it
// in; everything below the loop (sim/) builds its parts from it and never sees YAML.
// Defaults are SCENARIOS.md §1 (the paper's unicycle experiment).

#include <array>
#include <cstdint>
#include <numbers>
#include <string>

namespace obs_track {

inline constexpr int kScenarioSchemaVersion = 1;

enum class VehicleKind { unicycle };
enum class TargetKind { figure8 };
enum class NominalKind { one_step_mpc };
enum class FilterKind { none, cbf };
enum class FeedbackKind { state, output };
enum class IntegratorMethod { adams, bdf };

struct UnicycleParams {
  double speed_max = 0.3;                         // |v| <= 0.3 m/s, reversing allowed
  double turn_rate_max = std::numbers::pi / 4.0;  // |u2| <= pi/4 rad/s
  double accel_max = 0.3;                         // |u1| <= 0.3 m/s^2
};

// x_ta = cx + ax sin(w t), y_ta = cy + ay sin(2 w t), w = 2 pi / period.
struct Figure8Params {
  double amplitude_x = 7.0;
  double amplitude_y = 3.0;
  double period = 250.0;
  double center_x = 0.0;
  double center_y = 0.0;
};

struct InitialConditions {
  std::array<double, 2> relative_position{3.0, 1.0};  // tracker minus target, m
  double heading = 0.0;                               // rad
  double speed = 0.0;                                 // m/s
  std::array<double, 2> estimate_offset{0.6, -0.8};   // initial estimate minus truth, m
};

struct NoiseParams {
  std::uint64_t seed = 1;
  double range_std = 0.2;     // m
  double heading_std = 0.02;  // rad
  double speed_std = 0.01;    // m/s
};

// EKF on [x_r, y_r, psi, v] with measurements [range, heading, speed].
struct EkfParams {
  std::array<double, 4> process_std{0.003, 0.003, 0.01, 0.005};  // Q per step = diag(std^2)
  std::array<double, 4> initial_std{0.5, 0.5, 0.05, 0.02};       // P0 = diag(std^2)
  std::array<double, 3> measurement_std{0.2, 0.02, 0.01};        // R = diag(std^2)
};

struct OneStepMpcParams {
  int turn_rate_grid = 41;            // coarse grid over [-u2max, u2max] before refinement
  double turn_rate_tolerance = 1e-9;  // rad/s, golden-section bracket width
};

struct CbfParams {
  double gamma = 0.1;  // linear class-K gain alpha(B) = gamma B, 1/s
};

struct SimulationParams {
  double duration = 250.0;  // s
  double dt = 0.2;          // s, control and estimation period (5 Hz)
};

struct IntegratorParams {
  IntegratorMethod method = IntegratorMethod::adams;
  double rtol = 1e-9;
  double atol = 1e-11;
  long max_steps = 20000;  // per sample interval: caps the work so no scenario hangs a sweep
};

struct Scenario {
  int schema_version = kScenarioSchemaVersion;
  std::string name;         // free text; defaults to the file's stem
  std::string source_path;  // the path as given on the command line (not written back)

  VehicleKind vehicle = VehicleKind::unicycle;
  UnicycleParams unicycle;

  TargetKind target = TargetKind::figure8;
  Figure8Params figure8;

  InitialConditions initial;
  NoiseParams noise;
  EkfParams ekf;

  NominalKind nominal = NominalKind::one_step_mpc;
  OneStepMpcParams one_step_mpc;

  FilterKind filter = FilterKind::none;
  CbfParams cbf;

  FeedbackKind feedback = FeedbackKind::state;

  SimulationParams simulation;
  IntegratorParams integrator;
};

const char* to_string(VehicleKind);
const char* to_string(TargetKind);
const char* to_string(NominalKind);
const char* to_string(FilterKind);
const char* to_string(FeedbackKind);
const char* to_string(IntegratorMethod);

}  // namespace obs_track
