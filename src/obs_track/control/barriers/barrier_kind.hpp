#pragma once
// Every barrier a scenario can enable, registered here and nowhere else: one X(name, Part) line
// in OBS_TRACK_BARRIERS (the build includes its part, <name>_barrier_part.hpp with its keys,
// the capability it needs and its builder, from it for barrier_registry.hpp, which only the few
// files that reach into the parts include: cmake/RegisteredParts.cmake). From that line come the BarrierKind
// value, its spelling (filter.barriers.<name> and the summary's barrier_<name>_* columns), its
// slot in BarrierParams, its section of keys, its place in the filter's list (the composition
// root, sim/build_parts.cpp), its summary statistics (sim/metrics.hpp) and its contract tests.
// docs/guide/extending.md, "A new barrier", walks through one.
//
// This header names the parts without their definitions (forward declarations), so that the
// scenario type and everything that only needs a barrier's name do not recompile when a part
// changes.

#include <array>
#include <cstddef>
#include <type_traits>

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
  X(max_range, MaxRangeBarrierPart)                 \
  X(bearing_rate, BearingRatePart)                  \
  X(separation, SeparationBarrierPart)              \
  X(team_information, TeamInformationBarrierPart)

namespace obs_track {

#define OBS_TRACK_BARRIER_DECLARATION(name, Part) struct Part;
OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_DECLARATION)
#undef OBS_TRACK_BARRIER_DECLARATION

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

// The kind a registered Part stands for.
template <class Part>
constexpr BarrierKind barrier_kind_of() {
#define OBS_TRACK_BARRIER_OF(name, P) \
  if constexpr (std::is_same_v<Part, P>) return BarrierKind::name;
  OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_OF)
#undef OBS_TRACK_BARRIER_OF
}

}  // namespace obs_track
