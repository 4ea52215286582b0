#pragma once
// Every nominal tracking controller a scenario can name (controller.nominal), registered here
// and nowhere else: one X(name, meaning) line in OBS_TRACK_NOMINALS. From it come NominalKind,
// kNominalKinds, its spelling and its meaning in the key reference. A nominal controller is
// written for the vehicles it can drive; each vehicle's part lists the ones it drives
// (Part::nominals, vehicles/*_part.hpp) and builds them (Part::build), so a new controller is its
// own files, this line and the line of each vehicle part that drives it; no other part changes
// (a vehicle that does not list it refuses it at the key, a located error).

#include <algorithm>
#include <array>

// X(name, meaning): `name` is the value of controller.nominal.
#define OBS_TRACK_NOMINALS(X)                                                        \
  X(one_step_mpc, "min ||tau_e(t + dt)||^2 over the input box, one sample ahead")    \
  X(backstepping, "the glider's backstepping tracking law (docs/model/glider.md)")   \
  X(observability_mpc, "the paper's Eq. 23: tracking and observability over N samples")

namespace obs_track {

#define OBS_TRACK_NOMINAL_ENUMERATOR(name, meaning) name,
enum class NominalKind { OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_ENUMERATOR) };
#undef OBS_TRACK_NOMINAL_ENUMERATOR

#define OBS_TRACK_NOMINAL_KIND(name, meaning) NominalKind::name,
inline constexpr std::array kNominalKinds{OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_KIND)};
#undef OBS_TRACK_NOMINAL_KIND

constexpr const char* to_string(NominalKind kind) {
  switch (kind) {
#define OBS_TRACK_NOMINAL_NAME(name, meaning) \
  case NominalKind::name: return #name;
    OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_NAME)
#undef OBS_TRACK_NOMINAL_NAME
  }
  return "?";
}

// What the controller is, in the key reference.
constexpr const char* description(NominalKind kind) {
  switch (kind) {
#define OBS_TRACK_NOMINAL_MEANING(name, meaning) \
  case NominalKind::name: return meaning;
    OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_MEANING)
#undef OBS_TRACK_NOMINAL_MEANING
  }
  return "?";
}

// Whether `kind` is in a vehicle part's list of the controllers it drives.
template <std::size_t N>
constexpr bool listed(const std::array<NominalKind, N>& nominals, NominalKind kind) {
  return std::find(nominals.begin(), nominals.end(), kind) != nominals.end();
}

}  // namespace obs_track
