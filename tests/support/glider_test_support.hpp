#pragma once
// Random glider states for the tests of the glider's controllers and barrier, and the
// feedback state (vehicles/glider/glider.hpp layout) a controller sees at them with exact measurements.

#include <Eigen/Core>

#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "test_support.hpp"

namespace obs_track::test {

// A model state whose position is relative to the target (horizontal), at depth 2 m, and the
// target's motion; drawn in a fixed order, so a seed gives the same cases.
struct RandomGliderCase {
  GliderState state;
  TargetState target;
};

inline RandomGliderCase random_glider_case(RandomPoints& rng) {
  RandomGliderCase c;
  c.state.rotation = rotation_from_euler(rng.uniform(-0.3, 0.3), rng.uniform(-0.8, 0.8), rng.uniform(-3, 3));
  c.state.velocity = Eigen::Vector3d(rng.uniform(0.1, 0.3), rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03));
  c.state.rate = Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2));
  c.state.position = Eigen::Vector3d(rng.uniform(-5, 5), rng.uniform(-5, 5), 2.0);
  c.target.position.setZero();
  c.target.velocity = Eigen::Vector2d(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15));
  c.target.acceleration = Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01));
  return c;
}

inline Feedback glider_feedback(const RandomGliderCase& c) {
  Feedback fb;
  fb.state.resize(GliderFeedbackIndex::size);
  const Eigen::Vector3d e = euler_from_rotation(c.state.rotation);
  fb.state << c.state.position, e, c.state.velocity, c.state.rate;
  fb.target = c.target;
  return fb;
}

}  // namespace obs_track::test
