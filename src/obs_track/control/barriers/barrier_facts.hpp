#pragma once
// What the rest of the program asks of the registered barriers without including their parts:
// each part's flags (the bound it keeps, the capability it needs, whether it is a team's), the
// enabled ones of a scenario, their builders and their own loops, answered once in
// barrier_registry.cpp, the one file besides the schema and the writer that reaches into every
// part. The metrics, the work limit, the composition root, the team reader and the tests that
// loop over every barrier go through these, so that a change to one barrier's part recompiles
// its own files and those few (docs/guide/extending.md, "What a change rebuilds").

#include <memory>
#include <string>
#include <vector>

#include "obs_track/control/barriers/barrier_kind.hpp"
#include "obs_track/control/barriers/barrier_params.hpp"
#include "obs_track/control/barriers/barrier_part.hpp"

namespace obs_track {

// A registered part's flags (Part::description, Part::range_bound, Part::needs, Part::needs_team).
struct BarrierFacts {
  const char* description = "";
  // The bound a barrier keeps on the distance to the target (RangeBound::none: an observability
  // barrier). A safety barrier outranks the observability ones: the filter gives those up first
  // when it cannot hold every hard one.
  RangeBound range_bound = RangeBound::none;
  VehicleCapability needs = VehicleCapability::none;
  // A team's barrier reads the other trackers, so a tracker alone is refused it.
  bool needs_team = false;
};

const BarrierFacts& facts_of(BarrierKind kind);

inline RangeBound range_bound_of(BarrierKind kind) { return facts_of(kind).range_bound; }
inline bool is_safety(BarrierKind kind) { return range_bound_of(kind) != RangeBound::none; }
inline bool needs_team(BarrierKind kind) { return facts_of(kind).needs_team; }
inline VehicleCapability needs_of(BarrierKind kind) { return facts_of(kind).needs; }

// Switches the barrier of `kind` on or off in `b`.
void set_enabled(BarrierParams& b, BarrierKind kind, bool enabled);

// The enabled barriers, in list order.
std::vector<BarrierKind> enabled_barriers(const BarrierParams& b);

// The enabled barriers that need a team, in list order.
std::vector<BarrierKind> enabled_team_barriers(const BarrierParams& b);

bool any_enabled(const BarrierParams& b);

// The enabled barriers that need a capability `capabilities` lacks (Part::needs), in list order:
// a scenario enabling one is refused at its `enabled` key (io/scenario_schema.cpp).
std::vector<BarrierKind> unsupported_barriers(const VehicleCapabilities& capabilities, const BarrierParams& b);

// An enabled safety barrier's bound on the distance (its distance and sampled-data buffer).
struct DistanceBound {
  BarrierKind kind;
  RangeBound bound;  // lower or upper
  double distance;
  double buffer;
};
std::vector<DistanceBound> enabled_distance_bounds(const BarrierParams& b);

// An enabled barrier's own loop per sample, as its part declares it (Part::work_per_sample, in
// the work limit's units: scenario/run_work.hpp); barriers without one are not listed.
struct BarrierLoop {
  BarrierKind kind;
  double work_per_sample;
};
std::vector<BarrierLoop> enabled_barrier_loops(const BarrierParams& b);

// The enabled barriers built by their parts (Part::build), in list order: the order of the
// timeseries' barrier columns.
std::vector<std::unique_ptr<Barrier>> build_enabled_barriers(const BarrierParams& b, const BarrierBuildContext& context);

}  // namespace obs_track
