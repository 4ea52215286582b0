#pragma once
// A target's path, known in closed form (or, for a recorded track, by interpolation) to the
// tracker: the barriers, the MPCs' predictions and the EKF's prediction use its velocity and
// acceleration. Every path lives in targets/ beside its parameters, and target_paths.hpp picks
// one by name (docs/guide/extending.md).

#include <Eigen/Core>

namespace obs_track {

struct TargetState {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
  Eigen::Vector2d acceleration;
  double depth = 0.0;  // m, positive down
};

class TargetPath {
 public:
  virtual ~TargetPath() = default;
  // The target at time t >= 0: position, velocity and acceleration, each the exact derivative of
  // the one before (tests check them against finite differences).
  virtual TargetState at(double t) const = 0;
};

}  // namespace obs_track
