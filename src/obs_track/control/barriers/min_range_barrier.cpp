#include "obs_track/control/barriers/min_range_barrier.hpp"

#include "obs_track/control/barriers/glider_relative_motion.hpp"
#include "obs_track/math/observability.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

// The distance the condition keeps: d_min + buffer, widened by k EKF standard deviations.
double buffered_reach(double distance, double buffer, double estimate_sigmas, const Eigen::MatrixXd& covariance) {
  double reach = distance + buffer;
  if (estimate_sigmas > 0.0 && covariance.rows() >= 2) {
    const double lambda_max = largest_eigenvalue_2x2(covariance.topLeftCorner<2, 2>());
    reach += estimate_sigmas * std::sqrt(std::max(0.0, lambda_max));
  }
  return reach;
}

}  // namespace

BarrierCondition UnicycleMinRangeBarrier::condition(const Feedback& fb) const {
  const Eigen::Vector4d s = fb.state.head<4>();
  const double cs = std::cos(s[2]), sn = std::sin(s[2]), v = s[3];
  const Eigen::Vector2d p = s.head<2>();
  const Eigen::Vector2d vr = v * Eigen::Vector2d(cs, sn) - fb.target.velocity;
  const double reach = buffered_reach(distance_, buffer_, estimate_sigmas_, fb.covariance);
  const double h_buffered = p.squaredNorm() - reach * reach;
  const double h_dot = 2.0 * p.dot(vr);
  BarrierCondition c;
  c.value = p.squaredNorm() - distance_ * distance_;
  c.drift = 2.0 * vr.squaredNorm() - 2.0 * p.dot(fb.target.acceleration) + 2.0 * rate_ * h_dot +
            rate_ * rate_ * h_buffered;
  c.gain = Eigen::Vector2d(2.0 * p.dot(Eigen::Vector2d(cs, sn)), 2.0 * v * p.dot(Eigen::Vector2d(-sn, cs)));
  return c;
}

BarrierCondition GliderMinRangeBarrier::condition(const Feedback& fb) const {
  const GliderRelativeMotion m = glider_relative_motion(model_, fb);
  const double reach = buffered_reach(distance_, buffer_, estimate_sigmas_, fb.covariance);
  const double r2 = m.position.squaredNorm();
  const double h_dot = 2.0 * m.position.dot(m.velocity);
  // h'' + 2 lambda h' + lambda^2 h_b = 2 ||v_r||^2 + 2 p_r . a_r(u) + 2 lambda h' + lambda^2 h_b.
  const double drift = 2.0 * m.velocity.squaredNorm() + 2.0 * rate_ * h_dot + rate_ * rate_ * (r2 - reach * reach);
  return glider_condition(m, r2 - distance_ * distance_, drift, 2.0 * m.position);
}

}  // namespace obs_track
