#pragma once
// Every barrier a scenario can enable, registered here and nowhere else: one X(name, Part) line
// in OBS_TRACK_BARRIERS and the include of its part (<name>_barrier_part.hpp: its parameters,
// keys, the capability it needs and its builder). From that line come the BarrierKind value,
// its spelling (filter.barriers.<name> and the summary's barrier_<name>_* columns), its
// BarrierParams member, its section of keys, its place in the filter's list (the composition
// root, sim/build_parts.cpp), its summary statistics (sim/metrics.hpp) and its contract tests.
// docs/guide/extending.md, "A new barrier", walks through one.

#include <array>
#include <cstddef>
#include <utility>

#include "obs_track/control/barriers/backup_set_barrier_part.hpp"
#include "obs_track/control/barriers/covariance_barrier_part.hpp"
#include "obs_track/control/barriers/det_op_barrier_part.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier_part.hpp"
#include "obs_track/control/barriers/max_range_barrier_part.hpp"
#include "obs_track/control/barriers/min_range_barrier_part.hpp"
#include "obs_track/control/barriers/stopping_distance_barrier_part.hpp"

// X(name, Part): `name` is the key section filter.barriers.<name> and the BarrierParams member
// holding Part::Params. The order is the order of the keys, of the filter's list (which is the
// order of the timeseries' barrier columns) and of the summary's barrier columns.
#define OBS_TRACK_BARRIERS(X)                       \
  X(det_op, DetOpBarrierPart)                       \
  X(inverse_condition, InverseConditionBarrierPart) \
  X(covariance, CovarianceBarrierPart)              \
  X(min_range, MinRangeBarrierPart)                 \
  X(stopping_distance, StoppingDistanceBarrierPart) \
  X(backup_set, BackupSetBarrierPart)               \
  X(max_range, MaxRangeBarrierPart)

namespace obs_track {

#define OBS_TRACK_BARRIER_ENUMERATOR(name, Part) name,
enum class BarrierKind { OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_ENUMERATOR) };
#undef OBS_TRACK_BARRIER_ENUMERATOR

#define OBS_TRACK_BARRIER_KIND(name, Part) BarrierKind::name,
inline constexpr std::array kBarrierKinds{OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_KIND)};
#undef OBS_TRACK_BARRIER_KIND

// How many barriers are registered: a filter holds at most this many conditions, which sizes
// its QP (math/small_qp.hpp; the bound is checked where the filter is built).
inline constexpr std::size_t kBarrierCount = kBarrierKinds.size();

constexpr std::size_t index_of(BarrierKind kind) { return static_cast<std::size_t>(kind); }

// The spelling of a barrier in scenario files and column names.
constexpr const char* to_string(BarrierKind kind) {
  switch (kind) {
#define OBS_TRACK_BARRIER_NAME(name, Part) \
  case BarrierKind::name: return #name;
    OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_NAME)
#undef OBS_TRACK_BARRIER_NAME
  }
  return "?";
}

// The parameters of every registered barrier, one member each (`det_op`, `min_range`, ...).
struct BarrierParams {
#define OBS_TRACK_BARRIER_MEMBER(name, Part) Part::Params name;
  OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_MEMBER)
#undef OBS_TRACK_BARRIER_MEMBER
};

// Calls f(Part{}, params) for every registered barrier in list order, with its parameters in
// `b` (const or not, as b is).
template <class Params, class F>
constexpr void for_each_barrier(Params& b, F&& f) {
#define OBS_TRACK_BARRIER_EACH(name, Part) f(Part{}, BarrierKind::name, b.name);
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

constexpr bool any_enabled(const BarrierParams& b) {
  bool any = false;
  for_each_barrier(b, [&](auto, BarrierKind, const auto& p) { any = any || p.enabled; });
  return any;
}

// Every barrier's section of keys, in list order (filter.barriers.<name>).
template <class Keys>
void declare_keys(Keys& keys, BarrierParams& b, const BarrierKeyOptions& options) {
  for_each_barrier(b, [&]<class Part>(Part, BarrierKind kind, typename Part::Params& p) {
    keys.section(to_string(kind), Part::description, [&](auto& k) { Part::declare(k, p, options); });
  });
}

}  // namespace obs_track
