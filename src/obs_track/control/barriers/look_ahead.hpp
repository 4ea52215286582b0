#pragma once
// Conditions taken a horizon T ahead with the input held (the bearing-rate and the team
// barriers, docs/model/barriers.md): the relative motion's second-order expansion
//   p_r(T) = p_r + v_r(u) T + a_r(u) T^2 / 2,   v_r(T) = v_r(u) + a_r(u) T,
// in which a speed and a turn rate both act, for a vehicle commanded in velocity or in
// acceleration. Such a condition is a low-degree polynomial in u: the filter gets it linearised
// about an input (central differences) and checks it exactly there (Barrier::linearised).

#include <Eigen/Core>
#include <cmath>

#include "obs_track/control/barrier.hpp"

namespace obs_track::look_ahead {

// The horizontal relative position and velocity T ahead with u held.
struct Ahead {
  Eigen::Vector2d position, velocity;
};
inline Ahead relative(const RelativeMotion& m, const Eigen::VectorXd& u, double T) {
  const Eigen::Vector2d v = m.velocity_at(u).head<2>(), a = m.acceleration_at(u).head<2>();
  return {m.position.head<2>() + T * v + 0.5 * T * T * a, v + T * a};
}

// A team member's position T ahead relative to the target's position T ahead: it keeps its
// velocity, the target moves as the feedback says (its acceleration included).
inline Eigen::Vector2d neighbour_relative(const Feedback& fb, const Eigen::Vector2d& position,
                                          const Eigen::Vector2d& velocity, double T) {
  const TargetState& q = fb.target;
  return position + T * velocity - (q.position + T * q.velocity + 0.5 * T * T * q.acceleration);
}

// The condition h_ahead(u) >= 0 linearised about u0 by central differences at a step far above
// rounding; `value` is what the condition reports as h.
template <class F>
BarrierCondition linearised(F&& h_ahead, const Eigen::VectorXd& u0, double value) {
  BarrierCondition c;
  c.value = value;
  const Eigen::Index n = u0.size();
  c.gain.resize(n);
  Eigen::VectorXd up = u0, down = u0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double step = 1e-5 * (1.0 + std::abs(u0[j]));
    up[j] = u0[j] + step;
    down[j] = u0[j] - step;
    c.gain[j] = (h_ahead(up) - h_ahead(down)) / (2.0 * step);
    up[j] = down[j] = u0[j];
  }
  c.drift = h_ahead(u0) - c.gain.dot(u0);
  return c;
}

// How many other trackers a team barrier sees (0 for a tracker alone).
inline std::size_t others(const BarrierContext& ctx) {
  return ctx.feedback.team ? ctx.feedback.team->positions.size() : 0;
}

// A team barrier's condition without other trackers: nothing to keep (h = 0, met whatever u).
inline BarrierCondition nothing_to_keep(Eigen::Index inputs) {
  BarrierCondition c;
  c.gain = InputGain::Zero(inputs);
  return c;
}

// The input a condition is taken about when the filter gives none (the statistics): zero.
inline Eigen::VectorXd about_input(const BarrierContext& ctx) {
  return ctx.input ? *ctx.input : Eigen::VectorXd::Zero(ctx.motion.inputs());
}

}  // namespace obs_track::look_ahead
