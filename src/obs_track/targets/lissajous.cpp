#include "obs_track/targets/lissajous.hpp"

#include <cmath>
#include <numbers>

namespace obs_track {

Lissajous::Lissajous(const LissajousParams& p)
    : ax_(p.amplitude_x),
      ay_(p.amplitude_y),
      wx_(p.frequency_x * 2.0 * std::numbers::pi / p.period),
      wy_(p.frequency_y * 2.0 * std::numbers::pi / p.period),
      phase_(p.phase),
      center_(p.center[0], p.center[1]),
      depth_(p.depth) {}

TargetState Lissajous::at(double t) const {
  const double ax = wx_ * t + phase_, ay = wy_ * t;
  TargetState s;
  s.position = center_ + Eigen::Vector2d(ax_ * std::sin(ax), ay_ * std::sin(ay));
  s.velocity = Eigen::Vector2d(ax_ * wx_ * std::cos(ax), ay_ * wy_ * std::cos(ay));
  s.acceleration = Eigen::Vector2d(-ax_ * wx_ * wx_ * std::sin(ax), -ay_ * wy_ * wy_ * std::sin(ay));
  s.depth = depth_;
  return s;
}

}  // namespace obs_track
