#pragma once
// A validated, fully resolved scenario: plain values only. The YAML loader (io/) fills it
// in; everything below the loop (sim/) builds its parts from it and never sees YAML.
// Defaults are the paper's unicycle experiment (docs/model/settings.md, "Unicycle").

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "obs_track/targets/target_paths.hpp"

namespace obs_track {

inline constexpr int kScenarioSchemaVersion = 1;

enum class VehicleKind { unicycle, glider };
enum class NominalKind { one_step_mpc, backstepping, observability_mpc };
enum class FilterKind { none, cbf };
enum class FeedbackKind { state, output };
enum class IntegratorMethod { adams, bdf };

struct UnicycleParams {
  double speed_max = 0.3;                         // |v| <= 0.3 m/s, reversing allowed
  double turn_rate_max = std::numbers::pi / 4.0;  // |u2| <= pi/4 rad/s
  double accel_max = 0.3;                         // |u1| <= 0.3 m/s^2
};

// Gliding robotic fish, parameter Set A and input box (docs/model/glider.md, "Parameters"). SI units,
// angles in rad.
struct GliderParams {
  double g = 9.8, rho = 1000.0;
  std::array<double, 3> mass{3.88, 9.9, 5.32};     // m1, m2, m3: rigid + added mass, kg
  double movable_mass = 0.8;                       // m_bar, kg
  double offset_mass = 3.7;                        // m_w, kg
  double offset_mass_z = 0.0015;                   // r_w3, m below the CB
  std::array<double, 3> inertia{0.8, 0.05, 0.08};  // J1, J2, J3, kg m^2
  std::array<double, 3> rate_damping{0.0, 0.0, 0.0};  // dJ1..dJ3, N m s
  double area = 0.012;                             // S, m^2
  double cd0 = 0.45, cd_alpha = 17.59, cd_delta = 1.0;
  double cfs_beta = -2.0, cfs_delta = 1.5;
  double cl0 = 0.075, cl_alpha = 19.58;
  bool lift_cos_alpha = false;                     // the later code's L cos(alpha) tweak
  double cm0 = 0.0076, cmp_alpha = 0.57;
  double cmr_beta = -0.3, cmy_beta = 5.0, cmy_delta = -0.2;
  std::array<double, 3> kq{-0.1, -0.5, -0.1};      // rate damping inside q_S, m s / rad
  // Input box: |m0| <= 0.1 kg, |r_p1| <= 0.02 m, |delta| <= 45 deg.
  double m0_max = 0.1, rp1_max = 0.02, delta_max = std::numbers::pi / 4.0;

  // Optional actuator dynamics (docs/model/glider.md, "Inputs and actuators"); off by default, when the
  // inputs act directly (ideal actuators, zero-order hold). When on, each actual input x_a
  // (m0, r_p1, delta) follows its command c through the same first-order servo with a rate
  // limit, x_a' = sat_{+-rate}(gain (c - x_a)). For the tail that is exactly the group's servo
  // delta' = sat_{+-60 deg/s}(9 (delta_c - delta)). For the pump and the movable mass only a
  // slew limit is assumed (no source gives one); the same fast servo (time constant 1/gain = 0.11 s,
  // short beside the 25 s a full pump swing takes) makes them a slew limit that settles
  // smoothly instead of chattering about the command.
  struct GliderActuators {
    bool slew_limits = false;
    double pump_rate = 0.008;                       // kg/s, |m0'| limit
    double mass_rate = 0.005;                       // m/s, |r_p1'| limit (5 mm/s)
    double tail_rate = std::numbers::pi / 3.0;      // rad/s, |delta'| limit (60 deg/s)
    double gain = 9.0;                              // 1/s, servo gain of all three
    bool operator==(const GliderActuators&) const = default;
  } actuators;

  // Member by member (the settled-glide cache, vehicles/settled_glide_cache.hpp, keys on it).
  bool operator==(const GliderParams&) const = default;
};


struct InitialConditions {
  std::array<double, 2> relative_position{3.0, 1.0};  // tracker minus target, m
  double heading = 0.0;                               // rad
  double speed = 0.0;                                 // m/s
  std::array<double, 2> estimate_offset{0.6, -0.8};   // initial estimate minus truth, m
};

// Glider start: depth and the constant inputs of the steady glide it starts in
// (docs/model/glider.md, "Steady glides");
// horizontal position and heading come from InitialConditions.
struct GliderInitial {
  double depth = 1.0;      // m
  double trim_m0 = 0.03;   // kg
  double trim_rp1 = 0.005; // m
};

struct NoiseParams {
  std::uint64_t seed = 1;
  double range_std = 0.2;     // m
  double heading_std = 0.02;  // rad
  double speed_std = 0.01;    // m/s
};

// Glider measurement noise (docs/model/settings.md, "Glider"): range; depth; roll, pitch, yaw; body velocities;
// body rates.
struct GliderNoiseParams {
  double range_std = 0.2, depth_std = 0.01, attitude_std = 0.01, velocity_std = 0.005, rate_std = 0.005;
};

// Glider EKF on the horizontal relative position only.
struct GliderEkfParams {
  double process_std = 0.003;  // per step, each axis, m
  double initial_std = 0.5;    // m
  double range_std = 0.2;      // R = range_std^2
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

// The observability metric O of paper Eq. 23, evaluated on O_p of the predicted state.
enum class ObservabilityMetric {
  barrier,            // O = -B = -det(O_p)^2: the paper's choice for Table III
  inverse_condition,  // O = -sigma_min / sigma_max of O_p (the other metric of the paper's [18])
};

// The observability-optimising MPC the paper compares against (Eq. 23; docs/model/controllers.md,
// "Observability MPC"):
// minimise sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j) over N held inputs, by NLopt
// SLSQP warm-started from the shifted previous solution. The unicycle optimises both inputs
// with its exact step; the glider optimises its tail angle over the model integrated by RK4
// (control/glider_observability_mpc.hpp says why and how).
struct ObservabilityMpcParams {
  int horizon = 5;             // N steps of dt
  double beta = 0.3;           // weight of the tracking term, in [0, 1]
  ObservabilityMetric metric = ObservabilityMetric::barrier;
  int max_evaluations = 200;   // SLSQP objective evaluations per sample, at most (NLopt maxeval)
  double tolerance = 1e-8;     // relative tolerance on the decision variables
  double prediction_step = 0.05;  // glider only: RK4 step of the horizon's prediction, s
};

// The glider's depth reference z_d. The paper (Section IV-D) gives it as "the current depth"
// of the glider: z_d = z, so the depth error is zero and the depth cycle comes from the pitch
// switch alone. The triangle wave between the switch depths is our earlier reconstruction,
// kept as the default so that the landed results do not move.
enum class DepthReference {
  current,   // z_d = z; the depth law holds only the glide's sink/climb rate, +-depth_rate
  triangle,  // z_d a triangle wave between depth_top and depth_bottom at depth_rate
};

// The glider's baseline tracking controller (docs/model/glider.md, "Backstepping": our reconstruction).
struct BacksteppingParams {
  double k_o = 1.0;       // along-track gain in the modified pitch error
  double c = std::numbers::pi / 9.0;  // pitch modification amplitude, rad
  double k_z = 0.08, k_1 = 0.9;       // depth backstepping gains
  double k_xi = 4.0, k_3 = 4.0;       // pitch backstepping gains
  double k_eta = 0.1;                  // course gain
  double lookahead = 3.0;              // Delta, m; also the pursuit threshold
  double turn_gain = 1.9;              // G, 1/m: psi_dot ~ G V_h delta
  double pitch_ref = 25.0 * std::numbers::pi / 180.0;  // |theta_d|, rad
  double depth_top = 1.0, depth_bottom = 5.0;          // m, pitch reference switches
  double depth_rate = 0.08;            // m/s, rate of the depth reference (either mode)
  DepthReference depth_reference = DepthReference::triangle;
};

// The barriers of the CBF filter (filter.barriers, control/barriers/). Each can be switched
// on alone or beside the others; the filter enforces all that are enabled in one QP. A soft
// barrier's condition gets a slack s >= 0 at cost penalty s^2 beside ||u - u_nom||^2.
// How the glider's det_op barrier sees the tail (glider only). The paper's Eq. 22 derivative
// takes the relative acceleration from the body acceleration v', where the tail enters only
// through its instantaneous side force (and drag). The tail steers mainly through the steady
// turn it sets up (psi' ~ G V_h delta, the steady spirals of the model), which v' at the current sample does not
// contain; turn_rate models the glider's horizontal acceleration as that steady turn instead.
enum class DetOpInput {
  acceleration,  // the paper's: D' from v'(u) of the model at the current state (exact, relative degree 1)
  turn_rate,     // D' from a_h = V_h (G V_h delta) n, the steady turn at the commanded tail angle
};

struct DetOpBarrierParams {        // the paper's B = det(O_p)^2 (Eq. 16), h = B - margin
  bool enabled = true;
  double margin = 0.0;             // B_min >= 0, (m^2/s)^2
  bool soft = false;
  double penalty = 1e4;
  DetOpInput input = DetOpInput::acceleration;  // glider only
};
struct InverseConditionBarrierParams {  // h = sigma_min / sigma_max of O_p - threshold
  bool enabled = false;
  double threshold = 0.1;          // in [0, 1)
  bool soft = false;
  double penalty = 1e4;
};
struct CovarianceBarrierParams {   // h = trace_max - trace(P_pos), exponential CBF
  bool enabled = false;
  double trace_max = 0.02;         // m^2
  double rate = 0.5;               // lambda, 1/s: double pole of the exponential CBF
  bool soft = false;
  double penalty = 1e4;
};
struct MinRangeBarrierParams {     // h = ||p_r||^2 - distance^2, exponential CBF
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double rate = 1.0;               // lambda, 1/s
  bool soft = false;
  double penalty = 1e4;
};
struct BarrierParams {
  DetOpBarrierParams det_op;
  InverseConditionBarrierParams inverse_condition;
  CovarianceBarrierParams covariance;
  MinRangeBarrierParams min_range;
};

// How the CBF filter's objective weighs a change of each input (control/cbf_filter.hpp).
enum class InputWeighting {
  unit,  // ||u - u_nom||^2 in the inputs' own units (the unicycle's default, paper Eq. 17)
  box,   // sum_i ((u_i - u_nom_i) / max|bound_i|)^2 (the glider's default: its inputs differ in scale)
};

// The CBF filter's solver settings (control/cbf_filter.hpp). The grid and SLSQP apply only where
// some condition is curved in the input; affine conditions are solved exactly.
struct CbfSolverParams {
  InputWeighting weighting = InputWeighting::unit;  // glider default: box
  int grid = 48;                 // intervals of the grid over each curved input (grid + 1 points and the nominal)
  int max_evaluations = 200;     // SLSQP's cap per polish
  double tolerance = 1e-10;      // SLSQP's relative step tolerance, and its constraint tolerance per unit of the row
  double fallback_penalty = 1e6; // penalty on a given-up hard barrier's slack (in units of its reach)
  double met_tolerance = 1e-9;   // relative: a condition counts as met at residual >= -met_tolerance * its size
  // A single hard curved barrier whose SLSQP polish fails: try the grid-then-polish solve before
  // the linearised point and the box maximiser (which can be far from the nominal). Off is the
  // behaviour of the two filters this core replaced; on, Table II's claim G2 rose from 76 to 81
  // of 100 seeds and every Table II test holds (docs/model/barriers.md). Not a scenario key.
  bool grid_on_solver_error = true;
};

struct CbfParams {
  double gamma = 0.1;  // linear class-K gain alpha(B) = gamma B, 1/s (glider default 0.5)
  BarrierParams barriers;  // det_op alone by default: the paper's filter
  CbfSolverParams solver;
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

// Scores of the recorded run, computed after it (they change nothing in the run). The
// empirical Gramian score (sim/empirical_gramian.hpp) sums over a sliding window of samples,
// perturbing the window's initial horizontal position by +-gramian_perturbation.
struct ScoreParams {
  int gramian_window = 10;             // samples (2 s at 5 Hz), >= 2
  double gramian_perturbation = 0.01;  // m, epsilon
};

// Testing aids that make a run fail on purpose, to check that a failure is reported and loses
// nothing (scenario key `fault`, never written unless set). Not part of any model.
struct FaultInjection {
  // From this time on (s) the integrator's right-hand side returns NaN, as a broken model would.
  std::optional<double> nonfinite_derivative_at;
};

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
const char* to_string(IntegratorMethod);
const char* to_string(ObservabilityMetric);
const char* to_string(DepthReference);
const char* to_string(DetOpInput);
const char* to_string(InputWeighting);

}  // namespace obs_track
