#include "obs_track/targets/straight_line.hpp"

namespace obs_track {

StraightLine::StraightLine(const LineParams& p)
    : start_(p.start[0], p.start[1]), velocity_(p.velocity[0], p.velocity[1]), depth_(p.depth) {}

TargetState StraightLine::at(double t) const {
  TargetState s;
  s.position = start_ + velocity_ * t;
  s.velocity = velocity_;
  s.acceleration = Eigen::Vector2d::Zero();
  s.depth = depth_;
  return s;
}

}  // namespace obs_track
