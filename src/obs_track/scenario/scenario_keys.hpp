#pragma once
// The scenario file's layout (schema version 1), declared once: every section in its order,
// the keys every vehicle shares, and where each part's own declarations go (the vehicle's
// through vehicles/vehicle_registry.hpp, a target path's through targets/target_paths.hpp). The
// reader (io/key_reader.hpp, io/scenario_schema.cpp), the writer of the resolved scenario.yaml,
// `obs_track keys` and configs/*.yaml are all derived from it.
//
// A declaration is a call on a Keys visitor (the reader, the writer, the lister or a name
// collector), each call naming the key, the member it sets, its range, unit and meaning:
//   real(key, double&, KeyRange, unit, meaning)         reals(key, std::array<double, N>&, ...)
//   optional_real(key, std::optional<double>&, ...)     integer(key, Int&, min, max, unit, meaning)
//   boolean(key, bool&, meaning)                        text(key, std::string&, meaning)
//   points(key, std::vector<std::array<double, 2>>&, min_count, unit, meaning)
//   choice(key, Enum&, allowed, meaning)                an enum spelled by its to_string names
//   variant(key, Enum&, allowed, meaning, f)            a choice whose value picks the keys f declares
//   section(key, meaning, f)                            a nested map whose keys f declares
// Checks spanning several keys (a duration that is a whole number of steps, a trim input
// inside the input box) and the work limits are not declarations: the schema runs them after
// reading (io/scenario_schema.cpp).

#include <string>
#include <type_traits>

#include "obs_track/control/barriers/barrier_registry.hpp"
#include "obs_track/generated/estimator_params.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/targets/target_paths.hpp"
#include "obs_track/vehicles/vehicle_registry.hpp"

namespace obs_track {

// vehicle.type's meaning, from the registered vehicles' descriptions.
inline const char* vehicle_type_meaning() {
  static const std::string text = [] {
    std::string t = "vehicle model: ";
    for (std::size_t i = 0; i < kVehicleKinds.size(); ++i) {
      if (i > 0) t += i + 1 == kVehicleKinds.size() ? " or " : ", ";
      t += std::string(to_string(kVehicleKinds[i])) + " (" +
           visit_vehicle(kVehicleKinds[i], []<class Part>(Part) { return Part::description; }) + ")";
    }
    return t + "; the defaults of every other section depend on it";
  }();
  return text.c_str();
}

// controller.nominal's meaning: each controller with the vehicles that it drives (Part::drives).
inline const char* nominal_meaning() {
  static const std::string text = [] {
    std::string t = "nominal tracking controller, one of the vehicle's: ";
    for (std::size_t i = 0; i < kNominalKinds.size(); ++i) {
      if (i > 0) t += i + 1 == kNominalKinds.size() ? " or " : ", ";
      std::string driven;
      for (VehicleKind v : kVehicleKinds)
        if (visit_vehicle(v, [&]<class Part>(Part) { return Part::drives(kNominalKinds[i]); }))
          driven += (driven.empty() ? "" : ", ") + std::string(to_string(v));
      t += std::string(to_string(kNominalKinds[i])) + " (" + description(kNominalKinds[i]) + "; " + driven + ")";
    }
    return t;
  }();
  return text.c_str();
}

// estimation.estimator's meaning: each estimator with the vehicles that have it (Part::estimates).
inline const char* estimator_meaning() {
  static const std::string text = [] {
    std::string t = "the estimator, one of the vehicle's or, for estimation.unknown: target, one of the target's "
                    "(every vehicle has those; default: the first of the side): ";
    for (std::size_t i = 0; i < kEstimatorKinds.size(); ++i) {
      if (i > 0) t += i + 1 == kEstimatorKinds.size() ? " or " : ", ";
      std::string has;
      for (VehicleKind v : kVehicleKinds)
        if (visit_vehicle(v, [&]<class Part>(Part) { return Part::estimates(kEstimatorKinds[i]); }))
          has += (has.empty() ? "" : ", ") + std::string(to_string(v));
      if (unknown_of(kEstimatorKinds[i]) == EstimationUnknown::target) has = "the target; every vehicle";
      t += std::string(to_string(kEstimatorKinds[i])) + " (" + description(kEstimatorKinds[i]) + "; " + has + ")";
    }
    return t;
  }();
  return text.c_str();
}

template <class Keys>
void declare_scenario_keys(Keys& keys, Scenario& s) {
  keys.integer("schema_version", s.schema_version, kScenarioSchemaVersion, kScenarioSchemaVersion, "-",
               "format of this file; must be 1");
  keys.text("name", s.name, "free text naming the run in the outputs; default: the file's stem");
  visit_vehicle(s.vehicle, [&]<class Part>(Part) {
    keys.section("vehicle", "the vehicle model and its parameters", [&](auto& k) {
      k.choice("type", s.vehicle, kVehicleKinds, vehicle_type_meaning());
      Part::vehicle_keys(k, s);
    });
    keys.section("target", "the target's path", [&](auto& k) {
      k.variant("type", s.target.type, kTargetKinds,
                "target path (docs/model/targets.md; figure8 is the paper's)",
                [&](auto& t) { declare_target_keys(t, s.target); });
    });
    keys.section("initial", "the true state at t = 0", [&](auto& k) {
      k.reals("relative_position", s.initial.relative_position,
              KeyRange::within(1e4, "m: ten kilometres, beyond any tracking run"), "m",
              "[x_r, y_r]: tracker minus target, horizontal");
      k.real("heading", s.initial.heading,
             KeyRange::within(1e3, "rad: 160 turns; a larger angle only loses digits in sin and cos"), "rad",
             "psi, the heading (yaw)");
      Part::initial_keys(k, s);
      k.reals("estimate_offset", s.initial.estimate_offset, KeyRange::within(1e4, "m: as relative_position"), "m",
              "the EKF's initial horizontal position estimate minus the truth; the rest of its state starts true");
    });
    keys.section("noise", "zero-mean Gaussian measurement noise, one measurement of each at every sample", [&](auto& k) {
      k.integer("seed", s.noise.seed, std::uint64_t{0}, UINT64_MAX, "-", "every random number derives from it (64-bit)");
      Part::noise_keys(k, s);
    });
    keys.section("ranging", "when the range reaches the estimator: an acoustic modem's schedule (every sample by default)",
                 [&](auto& k) { declare_keys(k, s.ranging); });
    keys.section("target_link",
                 "how the target's position reaches the tracker when it is communicated (estimation.unknown: tracker): "
                 "at every sample by default",
                 [&](auto& k) { declare_keys(k, s.target_link); });
    keys.section("estimation", "what the run estimates, and with which estimator", [&](auto& k) {
      k.choice("unknown", s.unknown, kEstimationUnknowns,
               "the side of the problem that is unknown: tracker (the paper's: the target's position is communicated, "
               "the tracker's relative position estimated) or target (the tracker knows its own position; the "
               "target's position and velocity are estimated from range; docs/model/target-localization.md)");
      k.choice("estimator", s.estimator, kEstimatorKinds, estimator_meaning());
      declare_keys(k, s.robust);
      // Each registered estimator with settings of its own: its section, estimation.<name>.
      auto section_of = [&]<class Params>(std::type_identity<Params>, const char* name) {
        if constexpr (!std::is_same_v<Params, NoEstimatorParams>)
          k.section(name, Params::section_meaning, [&](auto& t) { declare_keys(t, s.estimators.template of<Params>()); });
      };
#define OBS_TRACK_ESTIMATOR_SECTION(name, Params, unknown, meaning) section_of(std::type_identity<Params>{}, #name);
      OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_SECTION)
#undef OBS_TRACK_ESTIMATOR_SECTION
    });
    keys.section("ekf", "the vehicle's EKF", [&](auto& k) { Part::ekf_keys(k, s); });
    keys.section("controller", "the nominal tracking controller", [&](auto& k) {
      k.choice("nominal", s.nominal, kNominalKinds, nominal_meaning());
      Part::controller_keys(k, s);
    });
    keys.section("filter", "safety filter on the nominal input", [&](auto& k) {
      k.choice("type", s.filter, kFilterKinds, "none, or cbf: the observability CBF-QP (paper Eq. 17, 22)");
      k.real("gamma", s.cbf.gamma,
             KeyRange::positive.at_most(1e3, "1/s: a time constant far below the sample period"), "1/s",
             "class-K gain, alpha(B) = gamma B; keep it small (the unicycle's 0.1, the glider's 0.5)");
      k.section("barriers",
                "the barriers the CBF filter enforces together; at least one enabled with type cbf. Soft ones get a "
                "slack s >= 0 at cost penalty s^2; infeasible steps give up observability before min_range",
                [&](auto& b) { declare_keys(b, s.cbf.barriers, BarrierKeyOptions{Part::det_op_input}); });
      k.section("solver", "the CBF filter's solver: exact QP for affine conditions, grid then SLSQP for curved ones",
                [&](auto& v) { declare_keys(v, s.cbf.solver); });
    });
    keys.choice("feedback", s.feedback, kFeedbackKinds,
                "position the controllers use: state (true) or output (the EKF's estimate)");
    keys.section("simulation", "the run's length and sample period", [&](auto& k) { declare_keys(k, s.simulation); });
    keys.section("integrator", "CVODE, integrating the plant over each sample interval",
                 [&](auto& k) { declare_keys(k, s.integrator); });
    keys.section("scores", "scores of the recorded run, computed after it; they change nothing in the run",
                 [&](auto& k) { declare_keys(k, s.scores); });
    keys.section("fault", "testing aids (never written unless set)", [&](auto& k) { declare_keys(k, s.fault); });
  });
}

}  // namespace obs_track
