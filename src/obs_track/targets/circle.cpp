#include "obs_track/targets/circle.hpp"

#include <cmath>
#include <numbers>

namespace obs_track {

Circle::Circle(const CircleParams& p)
    : center_(p.center[0], p.center[1]),
      radius_(p.radius),
      w_((p.clockwise ? -2.0 : 2.0) * std::numbers::pi / p.period),
      phase_(p.phase),
      depth_(p.depth) {}

TargetState Circle::at(double t) const {
  const double a = phase_ + w_ * t;
  const Eigen::Vector2d radial(std::cos(a), std::sin(a));
  const Eigen::Vector2d tangent(-std::sin(a), std::cos(a));
  TargetState s;
  s.position = center_ + radius_ * radial;
  s.velocity = radius_ * w_ * tangent;
  s.acceleration = -radius_ * w_ * w_ * radial;
  s.depth = depth_;
  return s;
}

}  // namespace obs_track
