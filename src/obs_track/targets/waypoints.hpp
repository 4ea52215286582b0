#pragma once
// Target through waypoints at constant speed: straight legs joined by circular arcs of
// `corner_radius` tangent to both legs, so the velocity is continuous (its direction turns
// along the arc; the acceleration jumps from 0 to v^2 / r there). Where a corner's legs are too
// short for the radius, the arc shrinks to fit half of the shorter leg. Without `loop` the
// target keeps going straight past the last waypoint; with it the path is closed (the last
// waypoint joins the first, that corner rounded too) and repeats.

#include <array>
#include <string>
#include <vector>

#include "obs_track/scenario/key_range.hpp"
#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct WaypointsParams {
  std::vector<std::array<double, 2>> points{{-5.0, -5.0}, {5.0, -5.0}, {5.0, 5.0}, {-5.0, 5.0}};
  double speed = 0.1;
  double corner_radius = 1.0;
  bool loop = true;
  double depth = 0.0;
};

template <class Keys>
void declare_keys(Keys& keys, WaypointsParams& p) {
  keys.points("points", p.points, 2, "m", "the waypoints [[x, y], ...] in order, at least 2, consecutive ones distinct");
  keys.real("speed", p.speed, target_bounds::kSpeed, "m/s", "the target's constant speed");
  keys.real("corner_radius", p.corner_radius, target_bounds::kRadius, "m",
            "radius of the arcs that round the corners (smaller where the legs are short)");
  keys.boolean("loop", p.loop, "close the path (last waypoint back to the first) and repeat it");
  keys.real("depth", p.depth, target_bounds::kDepth, "m", "the target's constant depth, positive down");
}

// Empty when `p` makes a path, else what is wrong with it (a waypoint equal to the next, a leg
// that turns back on itself).
std::string waypoints_problem(const WaypointsParams& p);

class Waypoints : public TargetPath {
 public:
  explicit Waypoints(const WaypointsParams& params);  // requires waypoints_problem(params) empty
  TargetState at(double t) const override;

  double length() const { return total_; }  // of one pass (one lap with loop)

 private:
  struct Piece {
    double start;           // arc length at which the piece starts
    double length;
    Eigen::Vector2d from;   // its start point
    Eigen::Vector2d dir;    // its start direction (unit)
    double curvature = 0;   // 0: straight; +-1/r: an arc turning left (+) or right (-)
  };
  TargetState on(const Piece& piece, double s) const;

  std::vector<Piece> pieces_;
  double total_ = 0.0, speed_, depth_;
  bool loop_;
};

}  // namespace obs_track
