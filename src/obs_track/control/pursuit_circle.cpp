#include "obs_track/control/pursuit_circle.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

// R(psi)^T a: a world-frame vector in the body frame.
Eigen::Vector2d to_body(double psi, const Eigen::Vector2d& a) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * a.x() + s * a.y(), -s * a.x() + c * a.y()};
}

}  // namespace

PursuitCircle::PursuitCircle(const PursuitCircleParams& params, double dt)
    : p_(params), dt_(dt), gamma_(params.initial_parameter), last_gamma_(params.initial_parameter),
      last_rate_(params.angular_rate) {}

// p - p_d = (p - q) - r(gamma): only the relative position is needed.
Eigen::Vector2d PursuitCircle::body_error(const Feedback& fb, double gamma) const {
  const double a = gamma + p_.phase;
  const Eigen::Vector2d r(p_.radius * std::cos(a), p_.radius * std::sin(a));
  const Eigen::Vector2d rel(fb.state[0], fb.state[1]);
  return to_body(fb.state[2], rel - r) - Eigen::Vector2d(p_.offset, 0.0);
}

Eigen::VectorXd PursuitCircle::command(const Feedback& fb, const InputBox&) {
  const double psi = fb.state[2];
  const double a = gamma_ + p_.phase;
  const Eigen::Vector2d dr(-p_.radius * std::sin(a), p_.radius * std::cos(a));  // dr/dgamma
  const Eigen::Vector2d e = body_error(fb, gamma_);
  // The desired rate, with the team's coordination term (0 for a tracker alone).
  const double omega = p_.angular_rate + rate_correction_;
  const Eigen::Vector2d pd_rate_body = to_body(psi, fb.target.velocity + dr * omega);
  const Eigen::Vector2d v = pd_rate_body - Eigen::Vector2d(p_.gains[0] * e.x(), p_.gains[1] * e.y());
  Eigen::VectorXd u(2);
  u << v.x(), v.y() / -p_.offset;  // Delta^{-1} = diag(1, -1/delta)
  // The path parameter's law, then one explicit Euler step of gamma and gamma'.
  last_gamma_ = gamma_;
  last_gamma_rate_ = gamma_rate_;
  last_rate_ = omega;
  const double accel = std::clamp(-p_.path_gain * (gamma_rate_ - omega) + e.dot(to_body(psi, dr)),
                                  p_.parameter_acceleration_bounds[0], p_.parameter_acceleration_bounds[1]);
  gamma_ += dt_ * gamma_rate_;
  gamma_rate_ += dt_ * accel;
  return u;
}

double PursuitCircle::tracking_error(const Feedback& truth) const {
  const Eigen::Vector2d e = body_error(truth, last_gamma_);
  return std::sqrt(e.squaredNorm() + (last_gamma_rate_ - last_rate_) * (last_gamma_rate_ - last_rate_));
}

}  // namespace obs_track
