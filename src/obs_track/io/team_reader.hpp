#pragma once
// A scenario with `trackers:` (docs/model/teams.md, "The file"): the top level is read as a
// scenario of its own (every tracker's defaults, and the team's target, clock, integrator,
// scores and seed); each entry of `trackers:` is merged over it (maps key by key, anything else
// replaced; a `vehicle` section that names its type replaces the top level's whole) and read as
// a full scenario, so a tracker is checked exactly as a one-tracker file is, its problems located
// in the file and named "tracker N". `team:` holds the team's own settings (sim/team_params.hpp).

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/scenario/scenario_limits.hpp"

namespace obs_track::io {

// Whether `root` describes a team (it has `trackers` or `team`).
bool is_team_document(const YAML::Node& root);

// Reads the team into `scenario` (source_path and name set on entry). Every problem goes to
// `diagnostics`.
void read_team_scenario(const YAML::Node& root, Scenario& scenario, Diagnostics& diagnostics, LimitPolicy limits);

// A tracker alone that enables a team's barrier (separation, team_information): one located
// line each at its `enabled` key.
void refuse_team_barriers(const YAML::Node& root, const Scenario& scenario, Diagnostics& diagnostics);

// The settings a tracker's entry may not hold: they are the team's (one target, one clock).
inline constexpr const char* kTeamOnlyKeys[] = {"schema_version", "name",   "target", "simulation",
                                                "integrator",     "scores", "team",   "trackers"};

}  // namespace obs_track::io
