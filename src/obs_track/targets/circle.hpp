#pragma once
// Circle target: constant speed 2 pi radius / period around `center`, starting at angle `phase`
// from the x axis, counter-clockwise unless `clockwise`.

#include <array>

#include "obs_track/scenario/key_range.hpp"
#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct CircleParams {
  std::array<double, 2> center{0.0, 0.0};
  double radius = 5.0;
  double period = 250.0;
  double phase = 0.0;
  bool clockwise = false;
  double depth = 0.0;
};

template <class Keys>
void declare_keys(Keys& keys, CircleParams& p) {
  keys.reals("center", p.center, target_bounds::kPlace, "m", "the circle's centre [x, y]");
  keys.real("radius", p.radius, target_bounds::kRadius, "m", "radius");
  keys.real("period", p.period, target_bounds::kPeriod, "s", "time of one lap");
  keys.real("phase", p.phase, target_bounds::kAngle, "rad", "the start's angle from the x axis");
  keys.boolean("clockwise", p.clockwise, "direction of travel; false is counter-clockwise");
  keys.real("depth", p.depth, target_bounds::kDepth, "m", "the target's constant depth, positive down");
}

class Circle : public TargetPath {
 public:
  explicit Circle(const CircleParams& params);
  TargetState at(double t) const override;

 private:
  Eigen::Vector2d center_;
  double radius_, w_, phase_, depth_;
};

}  // namespace obs_track
