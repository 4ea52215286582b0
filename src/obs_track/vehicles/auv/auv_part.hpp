#pragma once
// The 3D kinematic AUV as a registered vehicle (vehicles/vehicle_parts.hpp): the keys it adds to
// each section of a scenario, declared once in vehicles/auv/auv_params.hpp, which of the shared
// parts it takes, and how its run's parts are built (vehicles/auv/auv_parts.hpp). Everything
// else of it (barriers, the CBF filter, the loop, the scores) it gets through the Vehicle
// interface: it has no barrier or filter code of its own.

#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct AuvPart {
  static constexpr VehicleKind kind = VehicleKind::auv;
  // The one-step MPC with its depth channel; no observability MPC of its own yet.
  static constexpr bool drives(NominalKind nominal) {
    switch (nominal) {
      case NominalKind::one_step_mpc: return true;
      case NominalKind::backstepping:
      case NominalKind::observability_mpc: return false;
    }
    return false;
  }
  static constexpr bool integrated_prediction = false;
  static constexpr bool det_op_input = false;

  // The shared start speed within its bound; the EKF's measurement stds left out default to the
  // true noise.
  template <class Checks>
  static void check(const Checks& c, Scenario& s) {
    const double limit = s.auv.vehicle.speed_max;
    c.expect("initial", "speed", s.initial.speed, s.initial.speed <= limit && s.initial.speed >= -limit,
             c.within_limit("a speed", "speed_max", limit));
    if (c.readable("noise") && c.readable("ekf") && !c.has("ekf", "measurement_std")) {
      const char* keys[] = {"range_std", "depth_std", "heading_std", "speed_std"};
      const AuvNoiseParams& n = s.auv.noise;
      const double levels[] = {n.range_std, n.depth_std, n.heading_std, n.speed_std};
      for (int i = 0; i < 4; ++i)
        c.default_from_noise(keys[i], levels[i], s.auv.ekf.measurement_std[static_cast<std::size_t>(i)],
                             "measurement_std", "the noise stds");
    }
  }

  template <class Keys>
  static void vehicle_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.auv.vehicle);
  }
  template <class Keys>
  static void initial_keys(Keys& keys, Scenario& s) {
    keys.real("speed", s.initial.speed, KeyRange::within(100.0, "m/s: as vehicle.speed_max"), "m/s",
              "v, the surge speed (|speed| <= vehicle.speed_max)");
    declare_keys(keys, s.auv.initial);
  }
  template <class Keys>
  static void noise_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.auv.noise);
  }
  template <class Keys>
  static void ekf_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.auv.ekf);
  }
  template <class Keys>
  static void controller_keys(Keys& keys, Scenario& s) {
    keys.section("one_step_mpc",
                 "min ||tau_e(t + dt)||^2 over the turn rate, with a depth channel beside it (docs/model/auv.md)",
                 [&](auto& k) {
                   declare_keys(k, s.one_step_mpc);
                   declare_keys(k, s.auv.depth);
                 });
  }
};

}  // namespace obs_track
