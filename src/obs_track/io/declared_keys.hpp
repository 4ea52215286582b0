#pragma once
// Every scenario key as declared once beside its part (scenario/scenario_keys.hpp), listed for
// the reference (`obs_track keys`, docs/reference/scenario-keys.md): per vehicle, the section,
// the key, its default as the resolved scenario writes it, its unit, range and meaning. And the
// commented defaults of a vehicle (configs/*.yaml), generated from the same declarations.

#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"

namespace obs_track::io {

struct DeclaredKey {
  std::string vehicle;  // "unicycle": the scenario's vehicle.type the key is listed under
  std::string section;  // "filter", "target (type: circle)"; a top-level key's own name ("feedback")
  std::string key;      // "target.radius"
  std::string default_text;  // empty for a section
  std::string unit;
  std::string range;    // "(0, 100]: why", ">= 0", "any", "one of a, b", "true or false", "text", "section"
  std::string meaning;
};

std::vector<DeclaredKey> declared_keys();

// configs/VEHICLE.yaml: every key of the vehicle at its default, one a line, each with a comment
// "unit, meaning (range)", sections with theirs.
std::string default_config(VehicleKind vehicle);

}  // namespace obs_track::io
