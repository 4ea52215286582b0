#pragma once
// What every registered barrier part (control/barriers/barrier_registry.hpp) shares: how it is
// built, the vehicle capabilities it may need, and the key helpers its declarations use. A part
// header holds its parameters and keys; this header and those stay free of the filter, the
// vehicles and the estimators, so that the scenario type (which holds every part's parameters)
// pulls in nothing else.

#include <memory>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

class Barrier;
class Estimator;

// A soft barrier's slack s >= 0 on its condition, paid for with penalty s^2 in the QP's
// objective beside ||u - u_nom||^2 (control/barrier.hpp); a hard one is a constraint.
struct BarrierSoftness {
  bool soft = false;
  double penalty = 1e4;
};

template <class Params>
BarrierSoftness softness_of(const Params& p) {
  return {p.soft, p.penalty};
}

// Which bound on the distance to the target a safety barrier keeps: none (an observability
// barrier), from below (min_range, stopping_distance, backup_set: the range at least its
// distance) or from above (the range at most its distance: a modem's reach, a tether). Safety
// barriers outrank the observability ones (the filter gives those up first), and the run's
// statistics count the samples whose true range broke each kind of bound.
enum class RangeBound { none, lower, upper };

// What a vehicle (or its estimator) may offer beyond the interface every vehicle implements; a
// barrier that needs one names it (Part::needs) and a scenario enabling it on a vehicle without
// it is refused at the key (io/scenario_schema.cpp), before a run starts.
struct VehicleCapabilities {
  bool braking_deceleration = false;  // Vehicle::braking_deceleration: stopping_distance
  bool backup_model = false;          // Vehicle::backup_model: backup_set
  bool covariance_model = false;      // Estimator::covariance_model: covariance
  // The input reaches the horizontal relative motion through its acceleration only (the
  // horizontal rows of its velocity_gain are zero, vehicles/relative_motion.hpp). The barriers
  // written as time derivatives of functions of the relative motion need it (det_op's and
  // inverse_condition's functions of the relative velocity need the input one derivative away;
  // min_range's and max_range's conditions take the acceleration's curvature in the input as
  // diagonal); bearing_rate, taken one sample ahead, does not. True for every vehicle but one
  // commanded in speed, which lacks the braking, backup and covariance models as well.
  bool acceleration_input = true;
};

enum class VehicleCapability { none, braking_deceleration, backup_model, covariance_model, acceleration_input };

// Whether a barrier needing `need` can be built on a vehicle with `c`.
constexpr bool has(const VehicleCapabilities& c, VehicleCapability need) {
  switch (need) {
    case VehicleCapability::none: return true;
    case VehicleCapability::braking_deceleration: return c.braking_deceleration;
    case VehicleCapability::backup_model: return c.backup_model;
    case VehicleCapability::covariance_model: return c.covariance_model;
    case VehicleCapability::acceleration_input: return c.acceleration_input;
  }
  return false;
}

// What a vehicle with `c` lacks for a barrier needing `need` (none: nothing).
constexpr VehicleCapability missing(const VehicleCapabilities& c, VehicleCapability need) {
  return has(c, need) ? VehicleCapability::none : need;
}

// What the capability is, in an error message: "vehicle auv has no <what>".
constexpr const char* describe(VehicleCapability need) {
  switch (need) {
    case VehicleCapability::none: return "requirement";
    case VehicleCapability::braking_deceleration: return "braking deceleration model (Vehicle::braking_deceleration)";
    case VehicleCapability::backup_model: return "backup model (Vehicle::backup_model)";
    case VehicleCapability::covariance_model: return "estimator covariance model (Estimator::covariance_model)";
    case VehicleCapability::acceleration_input:
      return "input that reaches its horizontal motion through its acceleration (it is commanded in velocity; "
             "bearing_rate takes such an input)";
  }
  return "requirement";
}

// Everything of a run a barrier's builder may need besides its own parameters.
struct BarrierBuildContext {
  double gamma = 0.1;          // filter.gamma, the first-order barriers' class-K gain
  double dt = 0.2;             // simulation.dt, the sample period
  const Estimator* estimator = nullptr;
  double det_op_turn_gain = 0.0;  // the vehicle's turn gain (Part::det_op_input vehicles), else 0
};

// Which keys apply to the vehicle at hand (its Part's flags).
struct BarrierKeyOptions {
  bool det_op_input = false;  // the vehicle's det_op barrier can see its input in two ways
};

namespace barrier_bounds {
// A pole of 1e3/s is a time constant of 1 ms, 200 times shorter than the sample period: the
// sampled condition cannot follow it.
inline constexpr KeyRange kRate = KeyRange::positive.at_most(1e3, "1/s: a time constant far below the sample period");
inline constexpr KeyRange kDistance = KeyRange::positive.at_most(1e4, "m: ten kilometres, beyond any run's distances");
}  // namespace barrier_bounds

template <class Keys, class Params>
void declare_softness(Keys& keys, Params& p) {
  keys.boolean("soft", p.soft, "true: a slack with the penalty below; false: a hard constraint");
  keys.real("penalty", p.penalty, KeyRange::positive, "-", "weight of the slack squared");
}

// The horizon of a barrier asked ahead with the input held (control/barriers/look_ahead.hpp):
// bearing_rate and the team's barriers, each with its own meaning.
template <class Keys>
void declare_horizon(Keys& keys, double& horizon, const char* meaning) {
  keys.real("horizon", horizon, KeyRange::positive.at_most(60.0, "s: beyond it the second-order expansion is no prediction"),
            "s", meaning);
}

// The keys every safety barrier on a distance bound shares (min_range, stopping_distance,
// backup_set, max_range): on or off, the distance, the sampled-data buffer (added to a lower
// bound, taken off an upper one) and the estimate's sigmas.
template <class Keys, class Params>
void declare_safety_distance(Keys& keys, Params& p,
                             const char* meaning = "least distance to the target on the filter's position",
                             bool upper_bound = false) {
  using namespace barrier_bounds;
  keys.boolean("enabled", p.enabled, "enforce this barrier");
  keys.real("distance", p.distance, kDistance, "m", meaning);
  keys.real("buffer", p.buffer, KeyRange::non_negative.at_most(1e4, "m: as the distance"), "m",
            upper_bound ? "taken off distance in the condition only: the sampled-data margin"
                        : "added to distance in the condition only: the sampled-data margin");
  keys.real("estimate_sigmas", p.estimate_sigmas,
            KeyRange::non_negative.at_most(100.0, "standard deviations: 100 sigma excludes everything"), "-",
            "k: the buffer grows by k EKF position standard deviations, k sqrt(lambda_max(P_pos))");
}

}  // namespace obs_track
