#pragma once
// The glider's layouts: which entry of its measurement, of the controllers' feedback state and of
// its input is which. Plain indices, so that its controllers, EKF and backup law name them
// without its class (glider.hpp).

namespace obs_track {

// Layout of Glider::measure (11 channels, noise-free there): the 3D range to the target, the
// depth, the ZYX Euler angles and the body velocity and rate.
struct GliderMeasurementIndex {
  static constexpr int range = 0, depth = 1, roll = 2, pitch = 3, yaw = 4;
  static constexpr int v1 = 5, v2 = 6, v3 = 7, w1 = 8, w2 = 9, w3 = 10;
  static constexpr int size = 11;
};

// Layout of Glider::feedback_state (12 numbers), what the controller and the barrier see:
// the horizontal relative position (tracker minus target; from the truth under state
// feedback, the estimate under output feedback), then the measured depth, Euler angles, body
// velocity and body rate (the measurement without its range channel).
struct GliderFeedbackIndex {
  static constexpr int x_r = 0, y_r = 1, depth = 2, roll = 3, pitch = 4, yaw = 5;
  static constexpr int v1 = 6, v2 = 7, v3 = 8, w1 = 9, w2 = 10, w3 = 11;
  static constexpr int size = 12;
};

// Layout of the input vector (plant hold, controller output, input box).
struct GliderInputIndex {
  static constexpr int m0 = 0, rp1 = 1, delta = 2;
  static constexpr int size = 3;
};

}  // namespace obs_track
