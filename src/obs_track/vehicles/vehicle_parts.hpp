#pragma once
// Every vehicle a scenario can name, one line each. The schema (io/scenario_schema.cpp), the
// writer of the resolved scenario, `obs_track keys` and the configs reach a vehicle's keys only
// through visit_vehicle, so a new vehicle is its folder, its part (vehicles/*_part.hpp: its keys
// per section), its VehicleKind value and one case here (the compiler flags a missing case,
// -Wswitch), and its case in sim/build_parts.cpp. docs/guide/extending.md walks through it.

#include <utility>

#include "obs_track/vehicles/auv/auv_part.hpp"
#include "obs_track/vehicles/glider_part.hpp"
#include "obs_track/vehicles/unicycle_part.hpp"

namespace obs_track {

// Calls f(Part{}) with the part of `kind`.
template <class F>
decltype(auto) visit_vehicle(VehicleKind kind, F&& f) {
  switch (kind) {
    case VehicleKind::unicycle: return std::forward<F>(f)(UnicyclePart{});
    case VehicleKind::glider: return std::forward<F>(f)(GliderPart{});
    case VehicleKind::auv: return std::forward<F>(f)(AuvPart{});
  }
  __builtin_unreachable();  // every VehicleKind has its case above (-Wswitch)
}

}  // namespace obs_track
