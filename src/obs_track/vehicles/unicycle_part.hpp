#pragma once
// The unicycle as a registered vehicle (vehicles/vehicle_parts.hpp): the keys it adds to each
// section of a scenario, declared once, and which of the shared parts it takes. The sections'
// shared keys are scenario/scenario_keys.hpp's.

#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct UnicyclePart {
  static constexpr VehicleKind kind = VehicleKind::unicycle;
  // The nominal controllers that drive it (a scenario naming another is a located error).
  static constexpr bool drives(NominalKind nominal) {
    switch (nominal) {
      case NominalKind::one_step_mpc:
      case NominalKind::observability_mpc: return true;
      case NominalKind::backstepping: return false;
    }
    return false;
  }
  // Its observability MPC predicts with the exact step (no prediction_step key), and its det_op
  // barrier sees the turn rate directly (no det_op.input key).
  static constexpr bool integrated_prediction = false;
  static constexpr bool det_op_input = false;

  // The checks spanning several of its keys (io/cross_key_checks.hpp), after reading, and the
  // EKF's measurement stds left out, which default to the true noise.
  template <class Checks>
  static void check(const Checks& c, Scenario& s) {
    const double limit = s.unicycle.speed_max;
    c.expect("initial", "speed", s.initial.speed, s.initial.speed <= limit && s.initial.speed >= -limit,
             c.within_limit("a speed", "speed_max", limit));
    if (c.readable("noise") && c.readable("ekf") && !c.has("ekf", "measurement_std")) {
      const char* keys[] = {"range_std", "heading_std", "speed_std"};
      const double levels[] = {s.noise.range_std, s.noise.heading_std, s.noise.speed_std};
      for (int i = 0; i < 3; ++i) c.default_from_noise(keys[i], levels[i], s.ekf.measurement_std[i], "measurement_std", "the noise stds");
    }
  }

  template <class Keys>
  static void vehicle_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.unicycle);
  }
  template <class Keys>
  static void initial_keys(Keys& keys, Scenario& s) {
    keys.real("speed", s.initial.speed, KeyRange::within(100.0, "m/s: as vehicle.speed_max"), "m/s",
              "v (|speed| <= vehicle.speed_max)");
  }
  template <class Keys>
  static void noise_keys(Keys& keys, Scenario& s) {
    keys.real("range_std", s.noise.range_std, KeyRange::non_negative.at_most(1e4, "m: noise beyond the run's distances"),
              "m", "std of the range ||tau_e||");
    keys.real("heading_std", s.noise.heading_std,
              KeyRange::non_negative.at_most(10.0, "rad: beyond it the noise wraps the circle"), "rad",
              "std of the heading psi");
    keys.real("speed_std", s.noise.speed_std, KeyRange::non_negative.at_most(100.0, "m/s: as vehicle.speed_max"), "m/s",
              "std of the speed v");
  }
  template <class Keys>
  static void ekf_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.ekf);
  }
  template <class Keys>
  static void controller_keys(Keys& keys, Scenario& s) {
    keys.section("one_step_mpc", "min ||tau_e(t + dt)||^2 over the turn rate", [&](auto& k) { declare_keys(k, s.one_step_mpc); });
    keys.section("observability_mpc",
                 "paper Eq. 23 (docs/model/controllers.md, \"Observability MPC\"): over N held inputs, minimise "
                 "sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j); NLopt SLSQP, warm-started",
                 [&](auto& k) { declare_keys(k, s.observability_mpc, integrated_prediction); });
  }
};

}  // namespace obs_track
