#pragma once
// A target that drifts at a constant velocity while swaying across it:
//   q(t) = start + drift t + (ax sin(w t + phase_x), ay sin(w t + phase_y)).
// With ax = 20 m, ay = 0, w = 0.01 rad/s, phase_x = pi and drift (0, 0.3) m/s it is the path of
// the target-localization setup (docs/model/target-localization.md): a slow swimmer wandering
// north, whose velocity changes too slowly for a constant-velocity model to notice over a few
// range periods, and too much over the run for one straight line.

#include <array>

#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct MeanderParams {
  std::array<double, 2> start{0.0, 0.0};      // m, the position at t = 0 less the sway's
  std::array<double, 2> drift{0.0, 0.3};      // m/s
  std::array<double, 2> amplitude{20.0, 0.0};  // m, [ax, ay]
  double angular_rate = 0.01;                  // rad/s, w
  std::array<double, 2> phase{3.141592653589793, 0.0};  // rad, [phase_x, phase_y]
  double depth = 0.0;
};

template <class Keys>
void declare_keys(Keys& keys, MeanderParams& p) {
  keys.reals("start", p.start, target_bounds::kPlace, "m", "[x0, y0]: q(0) less the sway's offset");
  keys.reals("drift", p.drift, target_bounds::kVelocity, "m/s", "the constant velocity of the drift");
  keys.reals("amplitude", p.amplitude, target_bounds::kSize, "m", "[ax, ay]: the sway's amplitude per axis");
  keys.real("angular_rate", p.angular_rate,
            KeyRange::non_negative.at_most(100.0, "rad/s: a sway faster than any vehicle follows"), "rad/s",
            "w, the sway's angular frequency");
  keys.reals("phase", p.phase, target_bounds::kAngle, "rad", "[phase_x, phase_y]");
  keys.real("depth", p.depth, target_bounds::kDepth, "m", "the target's constant depth, positive down");
}

class Meander : public TargetPath {
 public:
  explicit Meander(const MeanderParams& params) : p_(params) {}
  TargetState at(double t) const override;

 private:
  MeanderParams p_;
};

}  // namespace obs_track
