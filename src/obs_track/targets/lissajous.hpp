#pragma once
// Lissajous target: x = cx + ax sin(p w t + phase), y = cy + ay sin(q w t), w = 2 pi / period.
// The paper's figure-8 is p = 1, q = 2, phase 0; other frequency ratios (3:2, 3:4, ...) and
// phases give paths whose heading turns faster or more often, a harder test of a tracker and of
// the range-only estimate than the figure-8 (docs/model/targets.md).

#include <array>

#include "obs_track/scenario/key_range.hpp"
#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct LissajousParams {
  double amplitude_x = 7.0;
  double amplitude_y = 3.0;
  double frequency_x = 3.0;  // p, cycles of x per period
  double frequency_y = 2.0;  // q, cycles of y per period
  double phase = 0.0;        // rad, of x
  double period = 750.0;     // s: at p = 3 the x motion repeats every 250 s, as the figure-8's does
  std::array<double, 2> center{0.0, 0.0};
  double depth = 0.0;
};

template <class Keys>
void declare_keys(Keys& keys, LissajousParams& p) {
  // A frequency of 100 cycles per period is far beyond a path a vehicle could follow; the
  // period's own bound keeps p w finite.
  static constexpr KeyRange kFrequency = KeyRange::positive.at_most(100.0, "cycles per period: beyond any followable path");
  keys.real("amplitude_x", p.amplitude_x, target_bounds::kSize, "m", "ax");
  keys.real("amplitude_y", p.amplitude_y, target_bounds::kSize, "m", "ay");
  keys.real("frequency_x", p.frequency_x, kFrequency, "1", "p: cycles of x per period");
  keys.real("frequency_y", p.frequency_y, kFrequency, "1", "q: cycles of y per period");
  keys.real("phase", p.phase, target_bounds::kAngle, "rad", "phase of x; 0 starts at the centre");
  keys.real("period", p.period, target_bounds::kPeriod, "s", "w = 2 pi / period");
  keys.reals("center", p.center, target_bounds::kPlace, "m", "[cx, cy]");
  keys.real("depth", p.depth, target_bounds::kDepth, "m", "the target's constant depth, positive down");
}

class Lissajous : public TargetPath {
 public:
  explicit Lissajous(const LissajousParams& params);
  TargetState at(double t) const override;

 private:
  double ax_, ay_, wx_, wy_, phase_;
  Eigen::Vector2d center_;
  double depth_;
};

}  // namespace obs_track
