// The scenario's defaults, from the registered vehicles' parts (vehicles/vehicle_facts.hpp):
// the composition of every part's defaults is above the parts, so it is not in scenario.cpp.

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/vehicles/vehicle_facts.hpp"

namespace obs_track {

Scenario::Scenario() { facts_of(vehicle).set_defaults(*this); }

Scenario default_scenario(VehicleKind vehicle) {
  Scenario s;
  s.vehicle = vehicle;
  facts_of(vehicle).set_defaults(s);
  return s;
}

}  // namespace obs_track
