#pragma once
// Every estimator a scenario can name (estimation.estimator), registered here and nowhere else:
// one X(name, Params, unknown, meaning) line in OBS_TRACK_ESTIMATORS (the build includes its
// parameters' header, estimation/<Params in snake case>.hpp, from it). From it come EstimatorKind,
// kEstimatorKinds, its spelling, its meaning in the key reference and its slot of parameters in
// the scenario (EstimatorParams, of<Params>(); NoEstimatorParams for an estimator whose settings
// are its vehicle's, as each vehicle's own EKF, set in the vehicle's ekf section). As with the
// nominal controllers, each vehicle's part lists the estimators it has (Part::estimators) and
// builds the chosen one (Part::build); a scenario naming another is refused at the key.

#include <array>
#include <type_traits>

#include "obs_track/scenario/part_slots.hpp"

// X(name, Params, unknown, meaning): `name` is the value of estimation.estimator, `unknown` the
// side of the problem it estimates (estimation.unknown: the tracker's position relative to a
// communicated target, or the target's state from a tracker that knows its own).
#define OBS_TRACK_ESTIMATORS(X)                                                                               \
  X(ekf, NoEstimatorParams, tracker,                                                                          \
    "the vehicle's extended Kalman filter on its state relative to the target, from the range and its own "  \
    "measurements (its settings: the ekf section)")                                                           \
  X(target_cv, TargetCvParams, target,                                                                        \
    "an EKF on the target's position and velocity, constant-velocity model, from the range and the tracker's " \
    "known position (its settings: estimation.target_cv)")                                                    \
  X(target_singer, TargetSingerParams, target,                                                                \
    "an EKF on the target's position, velocity and acceleration, Singer's manoeuvre model (its settings: "    \
    "estimation.target_singer)")

namespace obs_track {

// Which side of the range-only problem a run estimates (estimation.unknown).
enum class EstimationUnknown {
  tracker,  // the paper's: the target's position is communicated, the tracker's estimated
  target,   // the dual: the tracker knows its position, the target's position and velocity are estimated
};
inline constexpr std::array kEstimationUnknowns{EstimationUnknown::tracker, EstimationUnknown::target};

constexpr const char* to_string(EstimationUnknown u) {
  return u == EstimationUnknown::tracker ? "tracker" : "target";
}

// The parameters of an estimator that has none of its own.
struct NoEstimatorParams {};
struct TargetCvParams;
struct TargetSingerParams;

#define OBS_TRACK_ESTIMATOR_ENUMERATOR(name, Params, unknown, meaning) name,
enum class EstimatorKind { OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_ENUMERATOR) };
#undef OBS_TRACK_ESTIMATOR_ENUMERATOR

#define OBS_TRACK_ESTIMATOR_KIND(name, Params, unknown, meaning) EstimatorKind::name,
inline constexpr std::array kEstimatorKinds{OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_KIND)};
#undef OBS_TRACK_ESTIMATOR_KIND

constexpr const char* to_string(EstimatorKind kind) {
  switch (kind) {
#define OBS_TRACK_ESTIMATOR_NAME(name, Params, unknown, meaning) \
  case EstimatorKind::name: return #name;
    OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_NAME)
#undef OBS_TRACK_ESTIMATOR_NAME
  }
  return "?";
}

// What the estimator is, in the key reference.
constexpr const char* description(EstimatorKind kind) {
  switch (kind) {
#define OBS_TRACK_ESTIMATOR_MEANING(name, Params, unknown, meaning) \
  case EstimatorKind::name: return meaning;
    OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_MEANING)
#undef OBS_TRACK_ESTIMATOR_MEANING
  }
  return "?";
}

// The side of the problem an estimator estimates.
constexpr EstimationUnknown unknown_of(EstimatorKind kind) {
  switch (kind) {
#define OBS_TRACK_ESTIMATOR_UNKNOWN(name, Params, unknown, meaning) \
  case EstimatorKind::name: return EstimationUnknown::unknown;
    OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_UNKNOWN)
#undef OBS_TRACK_ESTIMATOR_UNKNOWN
  }
  return EstimationUnknown::tracker;
}

// The slot of the first estimator whose parameters are Params.
template <class Params>
constexpr std::size_t estimator_slot_of() {
  std::size_t i = 0;
#define OBS_TRACK_ESTIMATOR_SLOT(name, P, unknown, meaning) \
  if (std::is_same_v<Params, P>) return i;         \
  ++i;
  OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_SLOT)
#undef OBS_TRACK_ESTIMATOR_SLOT
  return i;
}

// Every registered estimator's parameters, one slot each in list order, at their defaults
// (estimation/estimator_params.cpp); of<Params>() reads one.
struct EstimatorParams : PartSlots<kEstimatorKinds.size()> {
  EstimatorParams();

  template <class Params>
  Params& of() {
    static_assert(estimator_slot_of<Params>() < kEstimatorKinds.size(), "not a registered estimator's parameters");
    return at<Params>(estimator_slot_of<Params>());
  }
  template <class Params>
  const Params& of() const {
    static_assert(estimator_slot_of<Params>() < kEstimatorKinds.size(), "not a registered estimator's parameters");
    return at<Params>(estimator_slot_of<Params>());
  }
};

}  // namespace obs_track
