#pragma once
// Figure-8 target: x = cx + ax sin(w t), y = cy + ay sin(2 w t), w = 2 pi / period.

#include "obs_track/targets/target_path.hpp"

namespace obs_track {

class FigureEight {
 public:
  FigureEight(double amplitude_x, double amplitude_y, double period, Eigen::Vector2d center, double depth = 0.0);

  TargetState at(double t) const;

 private:
  double ax_, ay_, w_;
  Eigen::Vector2d center_;
  double depth_;
};

}  // namespace obs_track
