#pragma once
// The 3D kinematic AUV as a registered vehicle (vehicles/vehicle_registry.hpp): what it adds to a
// scenario (AuvSpec, the Scenario member `auv`), its keys per section, declared once in
// vehicles/auv/auv_params.hpp, which of the shared parts it takes, how its run's parts are
// built (vehicles/auv/auv_parts.cpp) and the claims its tables check
// (vehicles/auv/auv_claims.cpp). Everything else of it (barriers, the CBF filter, the loop, the
// scores) it gets through the Vehicle interface: it has no barrier or filter code of its own.
// Templates on the scenario type S, as in vehicles/unicycle/unicycle_part.hpp.

#include <cstddef>
#include <array>
#include <vector>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/control/one_step_mpc_params.hpp"
#include "obs_track/vehicles/auv/auv_params.hpp"

namespace obs_track {

struct Scenario;
struct TargetState;
struct LoopParts;
struct Claim;

struct AuvPart {
  using Spec = AuvSpec;
  // What vehicle.type names, in the key reference.
  static constexpr const char* description = "a 3D kinematic AUV, docs/model/auv.md";
  // The one-step MPC with its depth channel; no observability MPC of its own yet.
  static constexpr std::array nominals{NominalKind::one_step_mpc};
  static constexpr bool drives(NominalKind nominal) { return listed(nominals, nominal); }
  // The estimators it has (a scenario naming another is a located error): its own EKF.
  static constexpr std::array estimators{EstimatorKind::ekf};
  static constexpr bool estimates(EstimatorKind estimator) { return listed(estimators, estimator); }
  static constexpr bool integrated_prediction = false;
  static constexpr bool det_op_input = false;
  // Its number of inputs (Vehicle::input_names), which sizes the filter's QP (sim/build_parts.cpp).
  static constexpr int input_count = 3;
  // What it offers beyond the interface every vehicle implements (control/barriers/barrier_part.hpp):
  // its braking deceleration (stopping_distance), its backup model (backup_set) and its EKF's
  // covariance model (covariance). The contract tests check each flag against the vehicle.
  static constexpr VehicleCapabilities capabilities{.braking_deceleration = true, .backup_model = true,
                                                    .covariance_model = true};

  // The shared start speed within its bound; the EKF's measurement stds left out default to the
  // true noise.
  template <class S>
  static void defaults(S&) {}

  static void build(const Scenario& sc, const TargetState& target0, LoopParts& parts);

  // A1-A5, Table I's claims carried to the AUV; no Table III of the paper's.
  static const std::vector<Claim>& table_claims();
  static constexpr const char* comparison_table = nullptr;
  static constexpr double paper_run_time_ratio = 0.0;

  template <class Checks, class S>
  static void check(const Checks& c, S& s) {
    const double limit = spec_of<AuvPart>(s).vehicle.speed_max;
    c.expect("initial", "speed", s.initial.speed, s.initial.speed <= limit && s.initial.speed >= -limit,
             c.within_limit("a speed", "speed_max", limit));
    if (c.readable("noise") && c.readable("ekf") && !c.has("ekf", "measurement_std")) {
      const char* keys[] = {"range_std", "depth_std", "heading_std", "speed_std"};
      const AuvNoiseParams& n = spec_of<AuvPart>(s).noise;
      const double levels[] = {n.range_std, n.depth_std, n.heading_std, n.speed_std};
      for (int i = 0; i < 4; ++i)
        c.default_from_noise(keys[i], levels[i], spec_of<AuvPart>(s).ekf.measurement_std[static_cast<std::size_t>(i)],
                             "measurement_std", "the noise stds");
    }
  }

  template <class Keys, class S>
  static void vehicle_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<AuvPart>(s).vehicle);
  }
  template <class Keys, class S>
  static void initial_keys(Keys& keys, S& s) {
    keys.real("speed", s.initial.speed, KeyRange::within(100.0, "m/s: as vehicle.speed_max"), "m/s",
              "v, the surge speed (|speed| <= vehicle.speed_max)");
    declare_keys(keys, spec_of<AuvPart>(s).initial);
  }
  template <class Keys, class S>
  static void noise_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<AuvPart>(s).noise);
  }
  template <class Keys, class S>
  static void ekf_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<AuvPart>(s).ekf);
  }
  template <class Keys, class S>
  static void controller_keys(Keys& keys, S& s) {
    keys.section("one_step_mpc",
                 "min ||tau_e(t + dt)||^2 over the turn rate, with a depth channel beside it (docs/model/auv.md)",
                 [&](auto& k) {
                   declare_keys(k, s.nominals.template of<OneStepMpcParams>());
                   declare_keys(k, spec_of<AuvPart>(s).depth);
                 });
  }
};

}  // namespace obs_track
