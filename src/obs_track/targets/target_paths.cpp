#include "obs_track/targets/target_paths.hpp"

namespace obs_track {

TargetSpec::TargetSpec() : params(Figure8Params{}) {}

const char* to_string(TargetKind kind) {
  switch (kind) {
#define OBS_TRACK_TARGET_NAME(name, Params, Path) \
  case TargetKind::name: return #name;
    OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_NAME)
#undef OBS_TRACK_TARGET_NAME
  }
  return "?";
}

PathProblem path_problem(const WaypointsParams& params) {
  const std::string problem = waypoints_problem(params);
  if (problem.empty()) return {};
  return {"points", "waypoints making a path (" + problem + ")"};
}

std::unique_ptr<TargetPath> make_target_path(const TargetSpec& spec) {
  switch (spec.type) {
#define OBS_TRACK_TARGET_MAKE(name, Params, Path) \
  case TargetKind::name: return std::make_unique<Path>(spec.as<Params>());
    OBS_TRACK_TARGET_PATHS(OBS_TRACK_TARGET_MAKE)
#undef OBS_TRACK_TARGET_MAKE
  }
  __builtin_unreachable();
}

}  // namespace obs_track
