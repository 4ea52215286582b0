#pragma once
// The target paths a scenario can name (`target.type`), registered here and nowhere else: one
// X(name, Params, Path) line in OBS_TRACK_TARGET_PATHS (the build includes its header,
// targets/<Path in snake case>.hpp, from it for targets/target_paths.hpp, which only the files that
// reach into every path include: cmake/RegisteredParts.cmake). A new path is its file pair (its
// parameters with declare_keys, and its TargetPath with a constructor from them) and its line
// (docs/guide/extending.md).
//
// This header names the paths without their definitions (forward declarations), so that the
// scenario type does not recompile when a path changes.

#include <any>
#include <array>

// X(name, Params, Path): `target.type: name` reads `Params` and runs `Path`.
#define OBS_TRACK_TARGET_PATHS(X)                 \
  X(figure8, Figure8Params, FigureEight)          \
  X(circle, CircleParams, Circle)                 \
  X(line, LineParams, StraightLine)               \
  X(waypoints, WaypointsParams, Waypoints)        \
  X(recorded, RecordedTrackParams, RecordedTrack) \
  X(lissajous, LissajousParams, Lissajous)       \
  X(meander, MeanderParams, Meander)

namespace obs_track {

#define OBS_TRACK_TARGET_DECLARATION(name, Params, Path) \
  struct Params;                                        \
  class Path;
OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_DECLARATION)
#undef OBS_TRACK_TARGET_DECLARATION

#define OBS_TRACK_TARGET_ENUM(name, Params, Path) name,
enum class TargetKind { OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_ENUM) };
#undef OBS_TRACK_TARGET_ENUM

#define OBS_TRACK_TARGET_KIND(name, Params, Path) TargetKind::name,
inline constexpr std::array kTargetKinds{OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_KIND)};
#undef OBS_TRACK_TARGET_KIND

const char* to_string(TargetKind kind);

// `target:` of a scenario: the chosen path and its parameters, type-erased so that the scenario
// type does not include every path. Only the chosen path's parameters exist: choosing a path
// starts from its Params' defaults (visit_target_params in target_paths.hpp), and as<Params>()
// reads them (a logic error, std::bad_any_cast, for another path's).
struct TargetSpec {
  TargetSpec();  // figure8 with its defaults (target_paths.cpp)

  TargetKind type = TargetKind::figure8;
  std::any params;

  template <class Params>
  Params& as() {
    return std::any_cast<Params&>(params);
  }
  template <class Params>
  const Params& as() const {
    return std::any_cast<const Params&>(params);
  }
};

}  // namespace obs_track
