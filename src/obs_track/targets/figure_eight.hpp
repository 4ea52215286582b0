#pragma once
// Figure-8 target (the paper's): x = cx + ax sin(w t), y = cy + ay sin(2 w t), w = 2 pi / period.

#include <array>

#include "obs_track/scenario/key_range.hpp"
#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct Figure8Params {
  double amplitude_x = 7.0;
  double amplitude_y = 3.0;
  double period = 250.0;
  std::array<double, 2> center{0.0, 0.0};
  double depth = 0.0;  // m, positive down (the glider's target swims at this depth)
};

// The keys of `target` with `type: figure8`, declared once for the reader, the writer and the
// reference (io/target_keys.hpp).
template <class Keys>
void declare_keys(Keys& keys, Figure8Params& p) {
  keys.real("amplitude_x", p.amplitude_x, target_bounds::kSize, "m", "ax");
  keys.real("amplitude_y", p.amplitude_y, target_bounds::kSize, "m", "ay");
  keys.real("period", p.period, target_bounds::kPeriod, "s", "time of one figure-8, w = 2 pi / period");
  keys.reals("center", p.center, target_bounds::kPlace, "m", "[cx, cy]");
  keys.real("depth", p.depth, target_bounds::kDepth, "m",
            "the target's constant depth, positive down; 0 is the surface (the unicycle ignores it)");
}

class FigureEight : public TargetPath {
 public:
  explicit FigureEight(const Figure8Params& params);
  FigureEight(double amplitude_x, double amplitude_y, double period, Eigen::Vector2d center, double depth = 0.0);

  TargetState at(double t) const override;

 private:
  double ax_, ay_, w_;
  Eigen::Vector2d center_;
  double depth_;
};

}  // namespace obs_track
