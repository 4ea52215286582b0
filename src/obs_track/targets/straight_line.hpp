#pragma once
// Target on a straight line at constant velocity: p(t) = start + velocity t.

#include <array>

#include "obs_track/scenario/key_range.hpp"
#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct LineParams {
  std::array<double, 2> start{0.0, 0.0};
  std::array<double, 2> velocity{0.05, 0.0};
  double depth = 0.0;
};

template <class Keys>
void declare_keys(Keys& keys, LineParams& p) {
  keys.reals("start", p.start, target_bounds::kPlace, "m", "the position at t = 0 [x, y]");
  keys.reals("velocity", p.velocity, target_bounds::kVelocity, "m/s", "the constant velocity [vx, vy]");
  keys.real("depth", p.depth, target_bounds::kDepth, "m", "the target's constant depth, positive down");
}

class StraightLine : public TargetPath {
 public:
  explicit StraightLine(const LineParams& params);
  TargetState at(double t) const override;

 private:
  Eigen::Vector2d start_, velocity_;
  double depth_;
};

}  // namespace obs_track
