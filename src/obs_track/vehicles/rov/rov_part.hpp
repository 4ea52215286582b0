#pragma once
// The holonomic ROV as a registered vehicle (vehicles/vehicle_registry.hpp): what it adds to a
// scenario (RovSpec, the Scenario member `rov`), its keys per section, declared once in
// vehicles/rov/rov_params.hpp, which of the shared parts it takes, how its run's parts are built
// (vehicles/rov/rov_parts.cpp) and the claims its tables check (vehicles/rov/rov_claims.cpp).
// Everything else of it (barriers, the CBF filter, the loop, the scores) it gets through the
// Vehicle interface. Templates on the scenario type S, as in vehicles/unicycle/unicycle_part.hpp.

#include <cstddef>
#include <array>
#include <vector>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/vehicles/rov/rov_params.hpp"

namespace obs_track {

struct Scenario;
struct TargetState;
struct LoopParts;
struct Claim;

struct RovPart {
  using Spec = RovSpec;
  // What vehicle.type names, in the key reference.
  static constexpr const char* description = "a holonomic ROV of the BlueROV2 class, docs/model/rov.md";
  // Its one-step MPC (surge and sway, with heading and depth channels); no observability MPC.
  static constexpr std::array nominals{NominalKind::one_step_mpc};
  static constexpr bool drives(NominalKind nominal) { return listed(nominals, nominal); }
  // The estimators it has (a scenario naming another is a located error): its own EKF.
  static constexpr std::array estimators{EstimatorKind::ekf};
  static constexpr bool estimates(EstimatorKind estimator) { return listed(estimators, estimator); }
  static constexpr bool integrated_prediction = false;
  static constexpr bool det_op_input = false;
  // Its number of inputs (Vehicle::input_names), which sizes the filter's QP (sim/build_parts.cpp).
  static constexpr int input_count = 4;
  // Its braking deceleration, backup model and EKF covariance model (control/barriers/barrier_part.hpp).
  static constexpr VehicleCapabilities capabilities{.braking_deceleration = true, .backup_model = true,
                                                    .covariance_model = true};

  template <class S>
  static void defaults(S&) {}

  static void build(const Scenario& sc, const TargetState& target0, LoopParts& parts);

  // R1-R5, Table I's claims carried to the ROV; no Table III of the paper's.
  static const std::vector<Claim>& table_claims();
  static constexpr const char* comparison_table = nullptr;
  static constexpr double paper_run_time_ratio = 0.0;

  // The start's surge speed within its bound; the EKF's measurement stds left out default to the
  // true noise.
  template <class Checks, class S>
  static void check(const Checks& c, S& s) {
    const double limit = spec_of<RovPart>(s).vehicle.surge_max;
    c.expect("initial", "speed", s.initial.speed, s.initial.speed <= limit && s.initial.speed >= -limit,
             c.within_limit("a surge speed", "surge_max", limit));
    if (c.readable("noise") && c.readable("ekf") && !c.has("ekf", "measurement_std")) {
      const char* keys[] = {"range_std", "depth_std", "velocity_std"};
      const RovNoiseParams& n = spec_of<RovPart>(s).noise;
      const double levels[] = {n.range_std, n.depth_std, n.velocity_std};
      for (int i = 0; i < 3; ++i)
        c.default_from_noise(keys[i], levels[i], spec_of<RovPart>(s).ekf.measurement_std[static_cast<std::size_t>(i)],
                             "measurement_std", "the noise stds");
    }
  }

  template <class Keys, class S>
  static void vehicle_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<RovPart>(s).vehicle);
  }
  template <class Keys, class S>
  static void initial_keys(Keys& keys, S& s) {
    keys.real("speed", s.initial.speed, KeyRange::within(100.0, "m/s: as vehicle.surge_max"), "m/s",
              "u, the surge speed (|speed| <= vehicle.surge_max); sway, heave and yaw rate start at 0");
    declare_keys(keys, spec_of<RovPart>(s).initial);
  }
  template <class Keys, class S>
  static void noise_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<RovPart>(s).noise);
  }
  template <class Keys, class S>
  static void ekf_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<RovPart>(s).ekf);
  }
  template <class Keys, class S>
  static void controller_keys(Keys& keys, S& s) {
    keys.section("one_step_mpc",
                 "min ||tau_e(t + dt)||^2 over the surge and sway commands (exact, closed form), with heading and "
                 "depth channels beside it (docs/model/rov.md)",
                 [&](auto& k) { declare_keys(k, spec_of<RovPart>(s).track); });
  }
};

}  // namespace obs_track
