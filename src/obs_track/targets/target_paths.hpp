#pragma once
// The target paths a scenario can name (`target.type`), their parameters, and the one place that
// builds a path from them. Every list below is generated from OBS_TRACK_TARGET_PATHS, so a new
// path is its file pair beside these (its parameters with declare_keys, and its TargetPath with a
// constructor from them), its #include and its one line in that list (docs/guide/extending.md).

#include <array>
#include <memory>
#include <string>

#include "obs_track/targets/circle.hpp"
#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/targets/lissajous.hpp"
#include "obs_track/targets/recorded_track.hpp"
#include "obs_track/targets/straight_line.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/targets/waypoints.hpp"

// X(name, Params, Path): `target.type: name` reads `Params` (TargetSpec::name) and runs `Path`.
#define OBS_TRACK_TARGET_PATHS(X)                \
  X(figure8, Figure8Params, FigureEight)         \
  X(circle, CircleParams, Circle)                \
  X(line, LineParams, StraightLine)              \
  X(waypoints, WaypointsParams, Waypoints)       \
  X(recorded, RecordedTrackParams, RecordedTrack) \
  X(lissajous, LissajousParams, Lissajous)

namespace obs_track {

#define OBS_TRACK_TARGET_ENUM(name, Params, Path) name,
enum class TargetKind { OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_ENUM) };
#undef OBS_TRACK_TARGET_ENUM

#define OBS_TRACK_TARGET_KIND(name, Params, Path) TargetKind::name,
inline constexpr std::array kTargetKinds{OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_KIND)};
#undef OBS_TRACK_TARGET_KIND

const char* to_string(TargetKind kind);

// `target:` of a scenario: the chosen path and the parameters of each (only the chosen one's
// are read, written and used).
struct TargetSpec {
  TargetKind type = TargetKind::figure8;
#define OBS_TRACK_TARGET_MEMBER(name, Params, Path) Params name;
  OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_MEMBER)
#undef OBS_TRACK_TARGET_MEMBER
};

// Calls f(params) with the chosen path's parameters.
template <class F>
decltype(auto) visit_target_params(TargetSpec& spec, F&& f) {
  switch (spec.type) {
#define OBS_TRACK_TARGET_CASE(name, Params, Path) \
  case TargetKind::name: return std::forward<F>(f)(spec.name);
    OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_CASE)
#undef OBS_TRACK_TARGET_CASE
  }
  __builtin_unreachable();  // every TargetKind has its case (generated from the same list)
}

// The keys of the chosen path, declared once (the Keys visitor: reader, writer or reference).
template <class Keys>
void declare_target_keys(Keys& keys, TargetSpec& spec) {
  visit_target_params(spec, [&](auto& params) { declare_keys(keys, params); });
}

// What makes a path's parameters unusable beyond each key's range: the key to name and what it
// should be (waypoints that make no path), or an empty key (every path without such a check: this
// default).
struct PathProblem {
  std::string key, expected;
};
template <class Params>
PathProblem path_problem(const Params&) {
  return {};
}
PathProblem path_problem(const WaypointsParams& params);

// The path of a validated spec (a recorded track loaded, waypoints without problems).
std::unique_ptr<TargetPath> make_target_path(const TargetSpec& spec);

}  // namespace obs_track
