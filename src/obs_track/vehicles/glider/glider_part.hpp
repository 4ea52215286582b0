#pragma once
// The gliding robotic fish as a registered vehicle (vehicles/vehicle_registry.hpp): what it adds
// to a scenario (its Spec, the Scenario member `glider`), its keys per section, declared once,
// which of the shared parts it takes, its defaults, how its run's parts are built
// (vehicles/glider/glider_parts.cpp) and what the paper says of it (Table II's claims, Table III's T2).
// Templates on the scenario type S, as in vehicles/unicycle/unicycle_part.hpp.

#include <numbers>
#include <array>
#include <vector>

#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/vehicles/glider/glider_backstepping_params.hpp"
#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/vehicles/glider/glider_ekf_params.hpp"
#include "obs_track/vehicles/glider/glider_params.hpp"
#include "obs_track/targets/figure_eight.hpp"

namespace obs_track {

struct Scenario;
struct TargetState;
struct LoopParts;
struct Claim;

// Everything the glider adds to a scenario: its model, its start, the noise of its measurements,
// its EKF and its backstepping controller (whose depth and pitch laws its observability MPC keeps).
struct GliderSpec {
  GliderParams vehicle;
  GliderInitial initial;
  GliderNoiseParams noise;
  GliderEkfParams ekf;
  BacksteppingParams backstepping;
};

struct GliderPart {
  using Spec = GliderSpec;
  // What vehicle.type names, in the key reference.
  static constexpr const char* description = "the gliding robotic fish, a 3D rigid body, docs/model/glider.md";
  static constexpr std::array nominals{NominalKind::backstepping, NominalKind::observability_mpc};
  static constexpr bool drives(NominalKind nominal) { return listed(nominals, nominal); }
  // The estimators it has (a scenario naming another is a located error): its own EKF.
  static constexpr std::array estimators{EstimatorKind::ekf};
  static constexpr bool estimates(EstimatorKind estimator) { return listed(estimators, estimator); }
  // Its observability MPC integrates the model over the horizon (prediction_step), and its
  // det_op barrier can see the tail in two ways (det_op.input).
  static constexpr bool integrated_prediction = true;
  static constexpr bool det_op_input = true;
  // Its number of inputs (Vehicle::input_names), which sizes the filter's QP (sim/build_parts.cpp).
  static constexpr int input_count = 3;
  // What it offers beyond the interface every vehicle implements (control/barriers/barrier_part.hpp):
  // its braking deceleration (stopping_distance), its backup model (backup_set) and its EKF's
  // covariance model (covariance). The contract tests check each flag against the vehicle.
  static constexpr VehicleCapabilities capabilities{.braking_deceleration = true, .backup_model = true,
                                                    .covariance_model = true};

  // The checks spanning several of its keys (io/cross_key_checks.hpp), after reading: the start's
  // trim inputs lie in the input box (a zero net buoyancy gives no glide at all), the pitch
  // switches lie in order; and the EKF's range std left out defaults to the true noise.
  // The paper's glider experiment (docs/model/settings.md, "Glider"): target amplitudes 4 m x 2 m,
  // the backstepping controller, gamma 0.5, the filter's input weighted by the box.
  template <class S>
  static void defaults(S& s) {
    s.target.template as<Figure8Params>().amplitude_x = 4.0;
    s.target.template as<Figure8Params>().amplitude_y = 2.0;
    s.nominal = NominalKind::backstepping;
    s.cbf.gamma = 0.5;
    s.cbf.solver.weighting = decltype(s.cbf.solver.weighting)::box;
  }

  static void build(const Scenario& sc, const TargetState& target0, LoopParts& parts);

  static const std::vector<Claim>& table_claims();
  static constexpr const char* comparison_table = "T2";
  static constexpr double paper_run_time_ratio = 0.05;

  // The det_op barrier's turn_rate input reads the tail through the backstepping's steady-turn
  // gain G (filter.barriers.det_op.input).
  template <class S>
  static double det_op_turn_gain(const S& s) {
    return spec_of<GliderPart>(s).backstepping.turn_gain;
  }

  template <class Checks, class S>
  static void check(const Checks& c, S& s) {
    const GliderInitial& start = spec_of<GliderPart>(s).initial;
    const GliderParams& box = spec_of<GliderPart>(s).vehicle;
    c.expect("initial", "trim_m0", start.trim_m0, start.trim_m0 != 0.0 && start.trim_m0 <= box.m0_max && start.trim_m0 >= -box.m0_max,
             c.within_limit("a nonzero net buoyancy", "m0_max", box.m0_max));
    c.expect("initial", "trim_rp1", start.trim_rp1, start.trim_rp1 <= box.rp1_max && start.trim_rp1 >= -box.rp1_max,
             c.within_limit("a mass position", "rp1_max", box.rp1_max));
    // The pitch reference switches sign at depth_top going up and at depth_bottom going down.
    const BacksteppingParams& b = spec_of<GliderPart>(s).backstepping;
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
      c.default_from_noise("range_std", spec_of<GliderPart>(s).noise.range_std, spec_of<GliderPart>(s).ekf.range_std, "range_std", "noise.range_std");
  }

  template <class Keys, class S>
  static void vehicle_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<GliderPart>(s).vehicle);
  }
  template <class Keys, class S>
  static void initial_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<GliderPart>(s).initial);
  }
  template <class Keys, class S>
  static void noise_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<GliderPart>(s).noise);
  }
  template <class Keys, class S>
  static void ekf_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<GliderPart>(s).ekf);
  }
  // The glider's observability MPC keeps the backstepping's depth and pitch channels, so both
  // sections are valid whichever `nominal` picks.
  template <class Keys, class S>
  static void controller_keys(Keys& keys, S& s) {
    keys.section("backstepping", "docs/model/glider.md, \"Backstepping\" (our reconstruction)",
                 [&](auto& k) { declare_keys(k, spec_of<GliderPart>(s).backstepping); });
    keys.section("observability_mpc",
                 "paper Eq. 23 (docs/model/controllers.md, \"Glider\"): over N held tail angles, minimise "
                 "sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j) on the model integrated by RK4; m0 and r_p1 "
                 "from the backstepping's depth and pitch laws; NLopt SLSQP, warm-started",
                 [&](auto& k) { declare_keys(k, s.nominals.template of<ObservabilityMpcParams>(), integrated_prediction); });
  }
};

}  // namespace obs_track
