#include "obs_track/vehicles/rov/rov_one_step_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "obs_track/vehicles/rov/rov.hpp"

namespace obs_track {

namespace {

using Fb = RovFeedbackIndex;

double cost(const Eigen::Matrix2d& A, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (A * c + b).squaredNorm();
}

}  // namespace

Eigen::Vector2d rov_box_least_squares(const Eigen::Matrix2d& A, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                                      const Eigen::Vector2d& hi) {
  // Unconstrained: A^T A c = -A^T b (a convex quadratic; its minimiser in the box, if there is
  // one there, is the answer).
  const Eigen::Matrix2d G = A.transpose() * A;
  const Eigen::Vector2d g = A.transpose() * b;
  const double det = G(0, 0) * G(1, 1) - G(0, 1) * G(1, 0);
  if (det > 1e-14 * (G.squaredNorm() + std::numeric_limits<double>::min())) {
    // Cramer's rule on the 2x2 normal equations.
    const Eigen::Vector2d c(-(G(1, 1) * g[0] - G(0, 1) * g[1]) / det, -(G(0, 0) * g[1] - G(1, 0) * g[0]) / det);
    if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all()) return c;
  }
  // Else the minimiser is on the box's boundary: on each edge (one variable at a bound) the
  // cost is a 1-D convex quadratic in the other, minimised by a clamp; the best of the four.
  Eigen::Vector2d best = lo.cwiseMax(Eigen::Vector2d::Zero()).cwiseMin(hi);
  double best_cost = cost(A, b, best);
  for (int fixed = 0; fixed < 2; ++fixed) {
    const int free = 1 - fixed;
    for (const double at : {lo[fixed], hi[fixed]}) {
      Eigen::Vector2d c;
      c[fixed] = at;
      // d/dc_free: G(free, free) c_free + G(free, fixed) at + g(free) = 0.
      const double curvature = G(free, free);
      const double slope = G(free, fixed) * at + g[free];
      c[free] = curvature > 0.0 ? std::clamp(-slope / curvature, lo[free], hi[free]) : (slope > 0.0 ? lo[free] : hi[free]);
      const double value = cost(A, b, c);
      if (value < best_cost) {
        best_cost = value;
        best = c;
      }
    }
  }
  return best;
}

double rov_channel_command(double error, double dt, double time_constant, double lo, double hi) {
  // -expm1(-x) = 1 - exp(-x), without the cancellation for a long time constant.
  return std::clamp(error * -std::expm1(-dt / time_constant) / dt, lo, hi);
}

Eigen::VectorXd RovOneStepMpc::command(const Feedback& fb, const InputBox& box) {
  const Eigen::VectorXd& s = fb.state;
  const double heading_error = std::remainder(heading_reference_ - s[Fb::psi], 2.0 * std::numbers::pi);
  const double r_cmd = rov_channel_command(heading_error, dt_, track_.heading_time_constant, box.lower[3], box.upper[3]);
  const RovHorizontalMaps maps = rov_horizontal_maps(vehicle_, s[Fb::psi], s[Fb::r], r_cmd, dt_);
  const Eigen::Vector2d target_shift = fb.target.velocity * dt_ + 0.5 * dt_ * dt_ * fb.target.acceleration;
  const Eigen::Vector2d b = Eigen::Vector2d(s[Fb::x_r], s[Fb::y_r]) +
                            maps.from_velocity * Eigen::Vector2d(s[Fb::u], s[Fb::v]) - target_shift;
  const Eigen::Vector2d horizontal =
      rov_box_least_squares(maps.from_command, b, box.lower.head<2>(), box.upper.head<2>());
  const double z_ref = std::max(0.0, fb.target.depth + track_.depth_offset);
  const double w_cmd = rov_channel_command(z_ref - s[Fb::z], dt_, track_.depth_time_constant, box.lower[2], box.upper[2]);
  return Eigen::Vector4d(horizontal.x(), horizontal.y(), w_cmd, r_cmd);
}

}  // namespace obs_track
