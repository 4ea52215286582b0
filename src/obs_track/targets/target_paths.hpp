#pragma once
// The target paths a scenario can name (`target.type`), their parameters, and the one place that
// builds a path from them. A new path adds its file pair beside these, its enum value and
// parameter member here, and a case to each switch in target_paths.cpp (the compiler flags a
// missing case: -Wswitch).

#include <array>
#include <memory>

#include "obs_track/targets/circle.hpp"
#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/targets/recorded_track.hpp"
#include "obs_track/targets/straight_line.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/targets/waypoints.hpp"

namespace obs_track {

enum class TargetKind { figure8, circle, line, waypoints, recorded };
inline constexpr std::array kTargetKinds{TargetKind::figure8, TargetKind::circle, TargetKind::line,
                                         TargetKind::waypoints, TargetKind::recorded};
const char* to_string(TargetKind kind);

// `target:` of a scenario: the chosen path and the parameters of each (only the chosen one's
// are read, written and used).
struct TargetSpec {
  TargetKind type = TargetKind::figure8;
  Figure8Params figure8;
  CircleParams circle;
  LineParams line;
  WaypointsParams waypoints;
  RecordedTrackParams recorded;
};

// The keys of the chosen path, declared once (the Keys visitor: reader, writer or reference).
template <class Keys>
void declare_target_keys(Keys& keys, TargetSpec& spec) {
  switch (spec.type) {
    case TargetKind::figure8: return declare_keys(keys, spec.figure8);
    case TargetKind::circle: return declare_keys(keys, spec.circle);
    case TargetKind::line: return declare_keys(keys, spec.line);
    case TargetKind::waypoints: return declare_keys(keys, spec.waypoints);
    case TargetKind::recorded: return declare_keys(keys, spec.recorded);
  }
}

// The path of a validated spec (a recorded track loaded, waypoints without problems).
std::unique_ptr<TargetPath> make_target_path(const TargetSpec& spec);

}  // namespace obs_track
