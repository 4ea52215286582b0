#include "obs_track/targets/target_paths.hpp"

#include <stdexcept>

namespace obs_track {

const char* to_string(TargetKind kind) {
  switch (kind) {
    case TargetKind::figure8: return "figure8";
    case TargetKind::circle: return "circle";
    case TargetKind::line: return "line";
    case TargetKind::waypoints: return "waypoints";
    case TargetKind::recorded: return "recorded";
  }
  return "?";
}

std::unique_ptr<TargetPath> make_target_path(const TargetSpec& spec) {
  switch (spec.type) {
    case TargetKind::figure8: return std::make_unique<FigureEight>(spec.figure8);
    case TargetKind::circle: return std::make_unique<Circle>(spec.circle);
    case TargetKind::line: return std::make_unique<StraightLine>(spec.line);
    case TargetKind::waypoints: return std::make_unique<Waypoints>(spec.waypoints);
    case TargetKind::recorded:
      if (!spec.recorded.track) throw std::logic_error("make_target_path: recorded track not loaded");
      return std::make_unique<RecordedTrack>(spec.recorded.track, spec.recorded.depth);
  }
  throw std::logic_error("make_target_path: unknown target kind");
}

}  // namespace obs_track
