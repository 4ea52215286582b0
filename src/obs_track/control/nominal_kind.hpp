#pragma once
// Every nominal tracking controller a scenario can name (controller.nominal), registered here
// and nowhere else: one X(name, Params, meaning) line in OBS_TRACK_NOMINALS (the build includes
// its parameters' header, control/<Params in snake case>.hpp, from it). From it come
// NominalKind, kNominalKinds, its spelling, its meaning in the key reference and its slot of
// parameters in the scenario (NominalParams, of<Params>(); NoNominalParams for a controller
// whose settings are its vehicle's, as the glider's backstepping law). A nominal controller is
// written for the vehicles it can drive; each vehicle's part lists the ones it drives
// (Part::nominals, vehicles/*_part.hpp) and builds them (Part::build), so a new controller is its
// own files, this line and the line of each vehicle part that drives it; no other part changes
// (a vehicle that does not list it refuses it at the key, a located error).

#include <algorithm>
#include <array>
#include <type_traits>

#include "obs_track/scenario/part_slots.hpp"

// X(name, Params, meaning): `name` is the value of controller.nominal, Params its parameters
// (controller.<name>: declared by the vehicles that drive it).
#define OBS_TRACK_NOMINALS(X)                                                                            \
  X(one_step_mpc, OneStepMpcParams, "min ||tau_e(t + dt)||^2 over the input box, one sample ahead")      \
  X(backstepping, NoNominalParams, "the glider's backstepping tracking law (docs/model/glider.md)")      \
  X(observability_mpc, ObservabilityMpcParams, "the paper's Eq. 23: tracking and observability over N samples") \
  X(pursuit_circle, PursuitCircleParams,                                                                 \
    "pursuit on a circle about the (estimated) target, the target-localization setup's law "             \
    "(docs/model/target-localization.md)")

namespace obs_track {

// The parameters of a controller that has none of its own.
struct NoNominalParams {};

#define OBS_TRACK_NOMINAL_DECLARATION(name, Params, meaning) struct Params;
OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_DECLARATION)
#undef OBS_TRACK_NOMINAL_DECLARATION

#define OBS_TRACK_NOMINAL_ENUMERATOR(name, Params, meaning) name,
enum class NominalKind { OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_ENUMERATOR) };
#undef OBS_TRACK_NOMINAL_ENUMERATOR

#define OBS_TRACK_NOMINAL_KIND(name, Params, meaning) NominalKind::name,
inline constexpr std::array kNominalKinds{OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_KIND)};
#undef OBS_TRACK_NOMINAL_KIND

constexpr const char* to_string(NominalKind kind) {
  switch (kind) {
#define OBS_TRACK_NOMINAL_NAME(name, Params, meaning) \
  case NominalKind::name: return #name;
    OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_NAME)
#undef OBS_TRACK_NOMINAL_NAME
  }
  return "?";
}

// What the controller is, in the key reference.
constexpr const char* description(NominalKind kind) {
  switch (kind) {
#define OBS_TRACK_NOMINAL_MEANING(name, Params, meaning) \
  case NominalKind::name: return meaning;
    OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_MEANING)
#undef OBS_TRACK_NOMINAL_MEANING
  }
  return "?";
}

// The slot of the first controller whose parameters are Params.
template <class Params>
constexpr std::size_t nominal_slot_of() {
  std::size_t i = 0;
#define OBS_TRACK_NOMINAL_SLOT(name, P, meaning) \
  if (std::is_same_v<Params, P>) return i;      \
  ++i;
  OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_SLOT)
#undef OBS_TRACK_NOMINAL_SLOT
  return i;
}

// Every registered controller's parameters, one slot each in list order, at their defaults
// (control/nominal_params.cpp); of<Params>() reads one.
struct NominalParams : PartSlots<kNominalKinds.size()> {
  NominalParams();

  template <class Params>
  Params& of() {
    static_assert(nominal_slot_of<Params>() < kNominalKinds.size(), "not a registered controller's parameters");
    return at<Params>(nominal_slot_of<Params>());
  }
  template <class Params>
  const Params& of() const {
    static_assert(nominal_slot_of<Params>() < kNominalKinds.size(), "not a registered controller's parameters");
    return at<Params>(nominal_slot_of<Params>());
  }
};

}  // namespace obs_track
