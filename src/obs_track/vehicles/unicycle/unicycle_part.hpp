#pragma once
// The unicycle as a registered vehicle (vehicles/vehicle_registry.hpp): what it adds to a
// scenario (its Spec, the Scenario member `unicycle`), its keys per section, declared once,
// which of the shared parts it takes, how its run's parts are built (vehicles/unicycle/unicycle_parts.cpp)
// and what the paper says of it (Table I's claims, Table III's T1). The sections' shared keys
// are scenario/scenario_keys.hpp's. The key functions are templates on the scenario type S so
// that this header comes before Scenario (whose members the registry generates).

#include <array>
#include <vector>

#include "obs_track/control/one_step_mpc_params.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/vehicles/unicycle/unicycle_ekf_params.hpp"
#include "obs_track/scenario/key_range.hpp"
#include "obs_track/vehicles/unicycle/unicycle_params.hpp"

namespace obs_track {

struct Scenario;
struct TargetState;
struct LoopParts;
struct Claim;

// The std of each of the unicycle's measurements (noise section).
struct UnicycleNoiseParams {
  double range_std = 0.2;     // m
  double heading_std = 0.02;  // rad
  double speed_std = 0.01;    // m/s
};

template <class Keys>
void declare_keys(Keys& keys, UnicycleNoiseParams& p) {
  keys.real("range_std", p.range_std, KeyRange::non_negative.at_most(1e4, "m: noise beyond the run's distances"), "m",
            "std of the range ||tau_e||");
  keys.real("heading_std", p.heading_std,
            KeyRange::non_negative.at_most(10.0, "rad: beyond it the noise wraps the circle"), "rad",
            "std of the heading psi");
  keys.real("speed_std", p.speed_std, KeyRange::non_negative.at_most(100.0, "m/s: as vehicle.speed_max"), "m/s",
            "std of the speed v");
}

// Everything the unicycle adds to a scenario (its start is the shared `initial` section's).
struct UnicycleSpec {
  UnicycleParams vehicle;
  UnicycleNoiseParams noise;
  EkfParams ekf;
};

struct UnicyclePart {
  using Spec = UnicycleSpec;
  // What vehicle.type names, in the key reference.
  static constexpr const char* description = "kinematic, states x, y, psi, v";
  // The nominal controllers that drive it (a scenario naming another is a located error).
  static constexpr std::array nominals{NominalKind::one_step_mpc, NominalKind::observability_mpc};
  static constexpr bool drives(NominalKind nominal) { return listed(nominals, nominal); }
  // The estimators it has (a scenario naming another is a located error): its own EKF.
  static constexpr std::array estimators{EstimatorKind::ekf};
  static constexpr bool estimates(EstimatorKind estimator) { return listed(estimators, estimator); }
  // Its observability MPC predicts with the exact step (no prediction_step key), and its det_op
  // barrier sees the turn rate directly (no det_op.input key).
  static constexpr bool integrated_prediction = false;
  static constexpr bool det_op_input = false;
  // Its number of inputs (Vehicle::input_names), which sizes the filter's QP (sim/build_parts.cpp).
  static constexpr int input_count = 2;
  // What it offers beyond the interface every vehicle implements (control/barriers/barrier_part.hpp):
  // its braking deceleration (stopping_distance), its backup model (backup_set) and its EKF's
  // covariance model (covariance). The contract tests check each flag against the vehicle.
  static constexpr VehicleCapabilities capabilities{.braking_deceleration = true, .backup_model = true,
                                                    .covariance_model = true};

  // The checks spanning several of its keys (io/cross_key_checks.hpp), after reading, and the
  // EKF's measurement stds left out, which default to the true noise.
  // The paper's defaults are the Scenario's own (docs/model/settings.md, "Unicycle").
  template <class S>
  static void defaults(S&) {}

  // Builds the run's vehicle, start, measurement noise, EKF and nominal controller.
  static void build(const Scenario& sc, const TargetState& target0, LoopParts& parts);

  // Table I's claims C1-C5 (report/paper_claims.cpp), and Table III's comparison: its label and
  // the paper's CBF / MPC run-time ratio.
  static const std::vector<Claim>& table_claims();
  static constexpr const char* comparison_table = "T1";
  static constexpr double paper_run_time_ratio = 0.75;

  template <class Checks, class S>
  static void check(const Checks& c, S& s) {
    const double limit = spec_of<UnicyclePart>(s).vehicle.speed_max;
    c.expect("initial", "speed", s.initial.speed, s.initial.speed <= limit && s.initial.speed >= -limit,
             c.within_limit("a speed", "speed_max", limit));
    if (c.readable("noise") && c.readable("ekf") && !c.has("ekf", "measurement_std")) {
      const char* keys[] = {"range_std", "heading_std", "speed_std"};
      const UnicycleNoiseParams& n = spec_of<UnicyclePart>(s).noise;
      const double levels[] = {n.range_std, n.heading_std, n.speed_std};
      for (int i = 0; i < 3; ++i)
        c.default_from_noise(keys[i], levels[i], spec_of<UnicyclePart>(s).ekf.measurement_std[static_cast<std::size_t>(i)],
                             "measurement_std", "the noise stds");
    }
  }

  template <class Keys, class S>
  static void vehicle_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<UnicyclePart>(s).vehicle);
  }
  template <class Keys, class S>
  static void initial_keys(Keys& keys, S& s) {
    keys.real("speed", s.initial.speed, KeyRange::within(100.0, "m/s: as vehicle.speed_max"), "m/s",
              "v (|speed| <= vehicle.speed_max)");
  }
  template <class Keys, class S>
  static void noise_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<UnicyclePart>(s).noise);
  }
  template <class Keys, class S>
  static void ekf_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<UnicyclePart>(s).ekf);
  }
  template <class Keys, class S>
  static void controller_keys(Keys& keys, S& s) {
    keys.section("one_step_mpc", "min ||tau_e(t + dt)||^2 over the turn rate", [&](auto& k) { declare_keys(k, s.nominals.template of<OneStepMpcParams>()); });
    keys.section("observability_mpc",
                 "paper Eq. 23 (docs/model/controllers.md, \"Observability MPC\"): over N held inputs, minimise "
                 "sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j); NLopt SLSQP, warm-started",
                 [&](auto& k) { declare_keys(k, s.nominals.template of<ObservabilityMpcParams>(), integrated_prediction); });
  }
};

}  // namespace obs_track
