#pragma once
// The registered target paths' file pairs (targets/target_kind.hpp has the list), the dispatch
// to the chosen path's parameters and the one place that builds a path from them. Only the files
// that reach into every path include this header (the schema, the writer, the composition root).

#include <array>
#include <memory>
#include <string>

#include "obs_track/generated/target_paths.hpp"
#include "obs_track/targets/target_kind.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

// Calls f(params) with the chosen path's parameters; a path just chosen starts from its defaults.
template <class F>
decltype(auto) visit_target_params(TargetSpec& spec, F&& f) {
  switch (spec.type) {
#define OBS_TRACK_TARGET_CASE(name, Params, Path)                         \
  case TargetKind::name:                                                  \
    if (std::any_cast<Params>(&spec.params) == nullptr) spec.params = Params{}; \
    return std::forward<F>(f)(spec.as<Params>());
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
