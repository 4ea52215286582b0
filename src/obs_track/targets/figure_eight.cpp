#include "obs_track/targets/figure_eight.hpp"

#include <cmath>
#include <numbers>

namespace obs_track {

FigureEight::FigureEight(const Figure8Params& p)
    : FigureEight(p.amplitude_x, p.amplitude_y, p.period, Eigen::Vector2d(p.center[0], p.center[1]), p.depth) {}

FigureEight::FigureEight(double amplitude_x, double amplitude_y, double period, Eigen::Vector2d center, double depth)
    : ax_(amplitude_x), ay_(amplitude_y), w_(2.0 * std::numbers::pi / period), center_(center), depth_(depth) {}

TargetState FigureEight::at(double t) const {
  const double s1 = std::sin(w_ * t), c1 = std::cos(w_ * t);
  const double s2 = std::sin(2.0 * w_ * t), c2 = std::cos(2.0 * w_ * t);
  TargetState s;
  s.position = center_ + Eigen::Vector2d(ax_ * s1, ay_ * s2);
  s.velocity = Eigen::Vector2d(ax_ * w_ * c1, 2.0 * ay_ * w_ * c2);
  s.acceleration = Eigen::Vector2d(-ax_ * w_ * w_ * s1, -4.0 * ay_ * w_ * w_ * s2);
  s.depth = depth_;
  return s;
}

}  // namespace obs_track
