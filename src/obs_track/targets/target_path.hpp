#pragma once
// A target's horizontal path, known in closed form to the tracker (docs/model/settings.md, "Target").

#include <Eigen/Core>

namespace obs_track {

struct TargetState {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
  Eigen::Vector2d acceleration;
  double depth = 0.0;  // m, positive down; constant along the path
};

}  // namespace obs_track
