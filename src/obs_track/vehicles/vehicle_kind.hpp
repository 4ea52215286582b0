#pragma once
// Every vehicle a scenario can name, registered here and nowhere else: one X(name, Part) line in
// OBS_TRACK_VEHICLES (the build includes its part, vehicles/<name>/<name>_part.hpp, from it for
// vehicles/vehicle_registry.hpp, which only the few files that reach into the parts include:
// cmake/RegisteredParts.cmake). From that line come the VehicleKind value,
// its spelling in scenario files and CSV columns and its case in visit_vehicle, through which
// the schema, the writer of the resolved scenario, `obs_track keys`, the configs, the
// composition root (sim/build_parts.cpp), the work limits and the reports reach it. Nothing
// else names a vehicle. docs/guide/extending.md, "A vehicle", walks through a new one.
//
// This header names the parts without their definitions (forward declarations), so that the
// scenario type and everything that only needs a vehicle's name do not recompile when a part
// changes.

#include <any>
#include <array>
#include <type_traits>

// X(name, Part): `name` is the scenario's vehicle.type. The order is the order of `obs_track
// keys` and of the configs; the first is the default vehicle.
#define OBS_TRACK_VEHICLES(X) \
  X(unicycle, UnicyclePart)   \
  X(glider, GliderPart)       \
  X(auv, AuvPart)             \
  X(rov, RovPart)             \
  X(speed_unicycle, SpeedUnicyclePart)

namespace obs_track {

#define OBS_TRACK_VEHICLE_DECLARATION(name, Part) struct Part;
OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_DECLARATION)
#undef OBS_TRACK_VEHICLE_DECLARATION

#define OBS_TRACK_VEHICLE_ENUMERATOR(name, Part) name,
enum class VehicleKind { OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_ENUMERATOR) };
#undef OBS_TRACK_VEHICLE_ENUMERATOR

#define OBS_TRACK_VEHICLE_KIND(name, Part) VehicleKind::name,
inline constexpr std::array kVehicleKinds{OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_KIND)};
#undef OBS_TRACK_VEHICLE_KIND

// The spelling of a vehicle in scenario files (vehicle.type) and in CSV columns.
constexpr const char* to_string(VehicleKind kind) {
  switch (kind) {
#define OBS_TRACK_VEHICLE_NAME(name, Part) \
  case VehicleKind::name: return #name;
    OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_NAME)
#undef OBS_TRACK_VEHICLE_NAME
  }
  return "?";
}

// The kind a registered Part stands for.
template <class Part>
constexpr VehicleKind vehicle_kind_of() {
#define OBS_TRACK_VEHICLE_OF(name, P) \
  if constexpr (std::is_same_v<Part, P>) return VehicleKind::name;
  OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_OF)
#undef OBS_TRACK_VEHICLE_OF
}

// The chosen vehicle's Spec in a scenario (Scenario::vehicle_spec holds it, type-erased, so that
// the scenario type does not include every part). Asking for another vehicle's is a logic
// error (std::bad_any_cast): a part reads only its own scenarios.
template <class Part, class S>
typename Part::Spec& spec_of(S& s) {
  return std::any_cast<typename Part::Spec&>(s.vehicle_spec);
}
template <class Part, class S>
const typename Part::Spec& spec_of(const S& s) {
  return std::any_cast<const typename Part::Spec&>(s.vehicle_spec);
}

}  // namespace obs_track
