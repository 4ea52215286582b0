#pragma once
// The scenario file's keys (schema version 1): which exist, their types, ranges, defaults and
// the checks that span several of them. This file is the schema; the MapReader does the work.

#include "obs_track/io/map_reader.hpp"
#include "obs_track/scenario/scenario.hpp"

namespace obs_track::io {

// Reads the top-level map into `scenario`, whose fields hold the defaults on entry (and its
// name the file's stem). Every problem goes to the reader's Diagnostics.
void read_scenario(MapReader& root, Scenario& scenario);

}  // namespace obs_track::io
