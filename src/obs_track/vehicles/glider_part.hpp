#pragma once
// The gliding robotic fish as a registered vehicle (vehicles/vehicle_parts.hpp): the keys it
// adds to each section of a scenario, declared once, and which of the shared parts it takes.

#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct GliderPart {
  static constexpr VehicleKind kind = VehicleKind::glider;
  static constexpr bool drives(NominalKind nominal) {
    switch (nominal) {
      case NominalKind::backstepping:
      case NominalKind::observability_mpc: return true;
      case NominalKind::one_step_mpc: return false;
    }
    return false;
  }
  // Its observability MPC integrates the model over the horizon (prediction_step), and its
  // det_op barrier can see the tail in two ways (det_op.input).
  static constexpr bool integrated_prediction = true;
  static constexpr bool det_op_input = true;

  // The checks spanning several of its keys (io/cross_key_checks.hpp), after reading: the start's
  // trim inputs lie in the input box (a zero net buoyancy gives no glide at all), the pitch
  // switches lie in order; and the EKF's range std left out defaults to the true noise.
  template <class Checks>
  static void check(const Checks& c, Scenario& s) {
    const GliderInitial& start = s.glider_initial;
    const GliderParams& box = s.glider;
    c.expect("initial", "trim_m0", start.trim_m0, start.trim_m0 != 0.0 && start.trim_m0 <= box.m0_max && start.trim_m0 >= -box.m0_max,
             c.within_limit("a nonzero net buoyancy", "m0_max", box.m0_max));
    c.expect("initial", "trim_rp1", start.trim_rp1, start.trim_rp1 <= box.rp1_max && start.trim_rp1 >= -box.rp1_max,
             c.within_limit("a mass position", "rp1_max", box.rp1_max));
    // The pitch reference switches sign at depth_top going up and at depth_bottom going down.
    const BacksteppingParams& b = s.backstepping;
    const char* section = "controller.backstepping";
    const bool ordered = b.depth_top < b.depth_bottom;
    if (c.has(section, "depth_bottom")) {
      c.expect(section, "depth_bottom", b.depth_bottom, ordered,
               "a depth > " + c.path_of(section, "depth_top") + " = " + c.number(b.depth_top));
    } else {
      c.expect(section, "depth_top", b.depth_top, ordered,
               "a depth < " + c.path_of(section, "depth_bottom") + " = " + c.number(b.depth_bottom));
    }
    if (c.readable("noise") && c.readable("ekf") && !c.has("ekf", "range_std"))
      c.default_from_noise("range_std", s.glider_noise.range_std, s.glider_ekf.range_std, "range_std", "noise.range_std");
  }

  template <class Keys>
  static void vehicle_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.glider);
  }
  template <class Keys>
  static void initial_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.glider_initial);
  }
  template <class Keys>
  static void noise_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.glider_noise);
  }
  template <class Keys>
  static void ekf_keys(Keys& keys, Scenario& s) {
    declare_keys(keys, s.glider_ekf);
  }
  // The glider's observability MPC keeps the backstepping's depth and pitch channels, so both
  // sections are valid whichever `nominal` picks.
  template <class Keys>
  static void controller_keys(Keys& keys, Scenario& s) {
    keys.section("backstepping", "docs/model/glider.md, \"Backstepping\" (our reconstruction)",
                 [&](auto& k) { declare_keys(k, s.backstepping); });
    keys.section("observability_mpc",
                 "paper Eq. 23 (docs/model/controllers.md, \"Glider\"): over N held tail angles, minimise "
                 "sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j) on the model integrated by RK4; m0 and r_p1 "
                 "from the backstepping's depth and pitch laws; NLopt SLSQP, warm-started",
                 [&](auto& k) { declare_keys(k, s.observability_mpc, integrated_prediction); });
  }
};

}  // namespace obs_track
