#pragma once
// Every vehicle a scenario can name, registered here and nowhere else: one X(name, Part) line
// in OBS_TRACK_VEHICLES and the include of its part. From that line come the VehicleKind value,
// its spelling in scenario files and CSV columns, its Scenario member (`Part::Spec name;`,
// scenario/scenario.hpp) and its case in visit_vehicle, through which the schema, the writer of
// the resolved scenario, `obs_track keys`, the configs, the composition root
// (sim/build_parts.cpp), the work limits and the reports reach it. Nothing else names a vehicle.
// docs/guide/extending.md, "A vehicle", walks through a new one.

#include <algorithm>
#include <array>
#include <utility>

#include "obs_track/vehicles/auv/auv_part.hpp"
#include "obs_track/vehicles/glider_part.hpp"
#include "obs_track/vehicles/rov/rov_part.hpp"
#include "obs_track/vehicles/unicycle_part.hpp"

// X(name, Part): `name` is the scenario's vehicle.type and the Scenario member holding
// Part::Spec. The order is the order of `obs_track keys` and of the configs.
#define OBS_TRACK_VEHICLES(X) \
  X(unicycle, UnicyclePart)   \
  X(glider, GliderPart)       \
  X(auv, AuvPart)             \
  X(rov, RovPart)

namespace obs_track {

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

// The most inputs any registered vehicle has: with kBarrierCount, what the CBF filter's QP must
// hold (checked at compile time in sim/build_parts.cpp).
#define OBS_TRACK_VEHICLE_INPUTS(name, Part) Part::input_count,
inline constexpr int kMaxVehicleInputs = std::max({OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_INPUTS)});
#undef OBS_TRACK_VEHICLE_INPUTS

// Calls f(Part{}) with the part of `kind`.
template <class F>
decltype(auto) visit_vehicle(VehicleKind kind, F&& f) {
  switch (kind) {
#define OBS_TRACK_VEHICLE_VISIT(name, Part) \
  case VehicleKind::name: return std::forward<F>(f)(Part{});
    OBS_TRACK_VEHICLES(OBS_TRACK_VEHICLE_VISIT)
#undef OBS_TRACK_VEHICLE_VISIT
  }
  __builtin_unreachable();  // the cases are generated from the one list above
}

}  // namespace obs_track
