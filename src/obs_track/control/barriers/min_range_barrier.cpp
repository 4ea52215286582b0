#include "obs_track/control/barriers/min_range_barrier.hpp"

#include "obs_track/math/observability.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

BarrierCondition UnicycleMinRangeBarrier::condition(const Feedback& fb) const {
  const Eigen::Vector4d s = fb.state.head<4>();
  const double cs = std::cos(s[2]), sn = std::sin(s[2]), v = s[3];
  const Eigen::Vector2d p = s.head<2>();
  const Eigen::Vector2d vr = v * Eigen::Vector2d(cs, sn) - fb.target.velocity;
  double reach = distance_ + buffer_;
  if (estimate_sigmas_ > 0.0 && fb.covariance.rows() >= 2) {
    const double lambda_max = largest_eigenvalue_2x2(fb.covariance.topLeftCorner<2, 2>());
    reach += estimate_sigmas_ * std::sqrt(std::max(0.0, lambda_max));
  }
  const double h_buffered = p.squaredNorm() - reach * reach;
  const double h_dot = 2.0 * p.dot(vr);
  BarrierCondition c;
  c.value = p.squaredNorm() - distance_ * distance_;
  c.drift = 2.0 * vr.squaredNorm() - 2.0 * p.dot(fb.target.acceleration) + 2.0 * rate_ * h_dot +
            rate_ * rate_ * h_buffered;
  c.gain = Eigen::Vector2d(2.0 * p.dot(Eigen::Vector2d(cs, sn)), 2.0 * v * p.dot(Eigen::Vector2d(-sn, cs)));
  return c;
}

}  // namespace obs_track
