#pragma once
// The speed unicycle as a registered vehicle (vehicles/vehicle_registry.hpp): its Spec, keys,
// controllers, estimators and build (speed_unicycle_parts.cpp). The paper's tables do not fly
// it: it is the target-localization setup's tracker (docs/model/target-localization.md).

#include <array>
#include <vector>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/control/pursuit_circle_params.hpp"
#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle_params.hpp"

namespace obs_track {

struct Scenario;
struct TargetState;
struct LoopParts;
struct Claim;

struct SpeedUnicyclePart {
  using Spec = SpeedUnicycleSpec;
  static constexpr const char* description = "kinematic, commanded in speed and turn rate; states x, y, psi, v";
  static constexpr std::array nominals{NominalKind::pursuit_circle};
  static constexpr bool drives(NominalKind nominal) { return listed(nominals, nominal); }
  static constexpr std::array estimators{EstimatorKind::ekf};
  static constexpr bool estimates(EstimatorKind estimator) { return listed(estimators, estimator); }
  static constexpr bool integrated_prediction = false;
  static constexpr bool det_op_input = false;
  static constexpr int input_count = 2;
  // Commanded in speed: its input moves the relative velocity directly, and no barrier obs_track
  // has is written for that (control/barriers/barrier_part.hpp); nor has it a braking model, a
  // backup model or a covariance model.
  static constexpr VehicleCapabilities capabilities{.acceleration_input = false};

  // Its one controller is the pursuit law.
  template <class S>
  static void defaults(S& s) {
    s.nominal = NominalKind::pursuit_circle;
  }

  static void build(const Scenario& sc, const TargetState& target0, LoopParts& parts);

  // No table of the paper's flies it.
  static const std::vector<Claim>& table_claims();
  static constexpr const char* comparison_table = nullptr;
  static constexpr double paper_run_time_ratio = 0.0;

  template <class Checks, class S>
  static void check(const Checks& c, S& s) {
    const SpeedUnicycleParams& v = spec_of<SpeedUnicyclePart>(s).vehicle;
    c.expect("vehicle", "speed_min", v.speed_min, v.speed_min <= v.speed_max,
             "a speed at most vehicle.speed_max = " + c.number(v.speed_max));
    c.expect("initial", "speed", s.initial.speed, s.initial.speed >= v.speed_min && s.initial.speed <= v.speed_max,
             "a speed within [vehicle.speed_min, vehicle.speed_max] = [" + c.number(v.speed_min) + ", " +
                 c.number(v.speed_max) + "]");
    const PursuitCircleParams& p = s.nominals.template of<PursuitCircleParams>();
    c.expect("controller.pursuit_circle", "offset", p.offset, p.offset != 0.0,
             "a nonzero offset (delta = 0 makes Delta = diag(1, -delta) singular)");
    c.expect("controller.pursuit_circle", "parameter_acceleration_bounds", p.parameter_acceleration_bounds[0],
             p.parameter_acceleration_bounds[0] <= p.parameter_acceleration_bounds[1], "[lower, upper] with lower <= upper");
  }

  template <class Keys, class S>
  static void vehicle_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<SpeedUnicyclePart>(s).vehicle);
  }
  template <class Keys, class S>
  static void initial_keys(Keys& keys, S& s) {
    keys.real("speed", s.initial.speed, KeyRange::within(100.0, "m/s: as vehicle.speed_max"), "m/s",
              "v, the speed held until the first command");
  }
  template <class Keys, class S>
  static void noise_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<SpeedUnicyclePart>(s).noise);
  }
  template <class Keys, class S>
  static void ekf_keys(Keys& keys, S& s) {
    declare_keys(keys, spec_of<SpeedUnicyclePart>(s).ekf);
  }
  template <class Keys, class S>
  static void controller_keys(Keys& keys, S& s) {
    keys.section("pursuit_circle",
                 "pursuit on a circle about the target the controller sees (docs/model/target-localization.md)",
                 [&](auto& k) { declare_keys(k, s.nominals.template of<PursuitCircleParams>()); });
  }
};

}  // namespace obs_track
