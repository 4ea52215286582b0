#pragma once
// The registered vehicles' parts (vehicles/vehicle_kind.hpp has the list): the include of each
// part, visit_vehicle and what is derived from all of them. Only the code that reaches into
// the parts includes this header (the schema, the writer, the composition root, the reports),
// so that a change to one part recompiles that part's folder and these few files.

#include <algorithm>
#include <utility>

#include "obs_track/vehicles/auv/auv_part.hpp"
#include "obs_track/vehicles/glider/glider_part.hpp"
#include "obs_track/vehicles/rov/rov_part.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle_part.hpp"
#include "obs_track/vehicles/unicycle/unicycle_part.hpp"
#include "obs_track/vehicles/vehicle_kind.hpp"

namespace obs_track {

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
