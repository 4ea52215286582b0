#pragma once
// The registered barriers' parts (control/barriers/barrier_kind.hpp has the list): the include
// of each part and what is derived from all of them. Only the code that reaches into the parts
// includes this header (the schema, the composition root, the metrics), so that a change to one
// barrier recompiles its own files and these few.

#include <utility>
#include <vector>

#include "obs_track/control/barriers/backup_set_barrier_part.hpp"
#include "obs_track/control/barriers/bearing_rate_barrier_part.hpp"
#include "obs_track/control/barriers/barrier_kind.hpp"
#include "obs_track/control/barriers/barrier_params.hpp"
#include "obs_track/control/barriers/covariance_barrier_part.hpp"
#include "obs_track/control/barriers/det_op_barrier_part.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_part.hpp"
#include "obs_track/control/barriers/max_range_barrier_part.hpp"
#include "obs_track/control/barriers/min_range_barrier_part.hpp"
#include "obs_track/control/barriers/separation_barrier_part.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier_part.hpp"
#include "obs_track/control/barriers/team_information_barrier_part.hpp"

namespace obs_track {

// Calls f(Part{}, params) for every registered barrier in list order, with its parameters in
// `b` (const or not, as b is).
template <class Params, class F>
void for_each_barrier(Params& b, F&& f) {
#define OBS_TRACK_BARRIER_EACH(name, Part) f(Part{}, BarrierKind::name, b.template of<Part>());
  OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_EACH)
#undef OBS_TRACK_BARRIER_EACH
}

// Calls f(Part{}) with the part of `kind`.
template <class F>
constexpr decltype(auto) visit_barrier(BarrierKind kind, F&& f) {
  switch (kind) {
#define OBS_TRACK_BARRIER_VISIT(name, Part) \
  case BarrierKind::name: return std::forward<F>(f)(Part{});
    OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_VISIT)
#undef OBS_TRACK_BARRIER_VISIT
  }
  __builtin_unreachable();  // the cases are generated from the one list above
}

// The bound a barrier keeps on the distance to the target (RangeBound::none: an observability
// barrier). A safety barrier outranks the observability ones: the filter gives those up first
// when it cannot hold every hard one.
constexpr RangeBound range_bound_of(BarrierKind kind) {
  return visit_barrier(kind, []<class Part>(Part) { return Part::range_bound; });
}
constexpr bool is_safety(BarrierKind kind) { return range_bound_of(kind) != RangeBound::none; }

// Whether a barrier is a team's (Part::needs_team): it reads the other trackers, so a tracker
// alone is refused it.
constexpr bool needs_team(BarrierKind kind) {
  return visit_barrier(kind, []<class Part>(Part) {
    if constexpr (requires { Part::needs_team; }) return Part::needs_team;
    else return false;
  });
}

// The enabled barriers that need a team, in list order.
inline std::vector<BarrierKind> enabled_team_barriers(const BarrierParams& b) {
  std::vector<BarrierKind> out;
  for_each_barrier(b, [&](auto, BarrierKind kind, const auto& p) {
    if (p.enabled && needs_team(kind)) out.push_back(kind);
  });
  return out;
}

inline bool any_enabled(const BarrierParams& b) {
  bool any = false;
  for_each_barrier(b, [&](auto, BarrierKind, const auto& p) { any = any || p.enabled; });
  return any;
}

// The enabled barriers that need a capability `capabilities` lacks (Part::needs), in list order:
// a scenario enabling one is refused at its `enabled` key (io/scenario_schema.cpp).
inline std::vector<BarrierKind> unsupported_barriers(const VehicleCapabilities& capabilities, const BarrierParams& b) {
  std::vector<BarrierKind> out;
  for_each_barrier(b, [&]<class Part>(Part, BarrierKind kind, const typename Part::Params& p) {
    if (p.enabled && !has(capabilities, Part::needs)) out.push_back(kind);
  });
  return out;
}

// Every barrier's section of keys, in list order (filter.barriers.<name>).
template <class Keys>
void declare_keys(Keys& keys, BarrierParams& b, const BarrierKeyOptions& options) {
  for_each_barrier(b, [&]<class Part>(Part, BarrierKind kind, typename Part::Params& p) {
    keys.section(to_string(kind), Part::description, [&](auto& k) { Part::declare(k, p, options); });
  });
}

}  // namespace obs_track
