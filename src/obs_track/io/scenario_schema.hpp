#pragma once
// The scenario file's keys (schema version 1): which exist, their types, ranges, defaults and
// the checks that span several of them. This file is the schema; the MapReader does the work.

#include "obs_track/io/map_reader.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track::io {

// Reads the top-level map into `scenario`, whose name (the file's stem) and source_path are set
// on entry: everything else starts from default_scenario(vehicle.type), so that a key left out
// takes that vehicle's default. Every problem goes to the reader's Diagnostics.
void read_scenario(MapReader& root, Scenario& scenario);

}  // namespace obs_track::io
