#pragma once
// A vehicle's Part::build reaching a nominal controller the vehicle has none of. The schema
// refuses such a scenario with a located error (controller.nominal: "expected a nominal
// controller of vehicle.type ..."), so reaching this is a bug in the caller, who built a
// Scenario by hand.

#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

[[noreturn]] void throw_unsupported_nominal(const Scenario& sc);

}  // namespace obs_track
