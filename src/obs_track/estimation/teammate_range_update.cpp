#include "obs_track/estimation/teammate_range_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace obs_track {

namespace {

// log det of the split-CI posterior covariance at weight w, less log det P (constant).
double split_log_det(double w, double a, double sigma2, double teammate, double n) {
  const double r = sigma2 + teammate / (1.0 - w);
  return (1.0 - n) * std::log(w) + std::log(r) - std::log(a + r * w);
}

// The weight in (0, 1) that minimises split_log_det, or 1 (no update) when none does better:
// the best of a grid, refined by a golden-section search between its neighbours.
double split_weight(double a, double sigma2, double teammate, double n) {
  constexpr int kGrid = 64;
  int best = 0;
  double best_f = std::numeric_limits<double>::infinity();
  for (int i = 1; i < kGrid; ++i) {
    const double f = split_log_det(static_cast<double>(i) / kGrid, a, sigma2, teammate, n);
    if (f < best_f) {
      best_f = f;
      best = i;
    }
  }
  constexpr double kGolden = 0.6180339887498949;
  double lo = static_cast<double>(best - 1) / kGrid, hi = static_cast<double>(best + 1) / kGrid;
  lo = std::max(lo, 1e-9);
  hi = std::min(hi, 1.0 - 1e-9);
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = split_log_det(x1, a, sigma2, teammate, n), f2 = split_log_det(x2, a, sigma2, teammate, n);
  for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
    if (f1 > f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = split_log_det(x2, a, sigma2, teammate, n);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = split_log_det(x1, a, sigma2, teammate, n);
    }
  }
  const double w = 0.5 * (lo + hi);
  // At w = 1 the update is none: log det P+ - log det P = 0.
  return split_log_det(w, a, sigma2, teammate, n) < 0.0 ? w : 1.0;
}

}  // namespace

UpdateReport teammate_range_update(Belief& belief, const TeammateRange& r) {
  const Eigen::Vector2d d = belief.mean.head<2>() - r.teammate_relative;
  const double predicted = std::sqrt(d.squaredNorm() + r.depth_offset * r.depth_offset);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(1, belief.mean.size());
  Eigen::Vector2d g = Eigen::Vector2d::Zero();  // d rho / d x, and minus d rho / d x_j
  if (predicted > 0.0) g = d / predicted;
  H(0, 0) = g.x();
  H(0, 1) = g.y();
  const double along = g.dot(r.teammate_covariance * g);  // the teammate's variance carried into the range
  const Eigen::VectorXd innovation = Eigen::VectorXd::Constant(1, r.range - predicted);
  if (r.rule == TeammateRangeRule::independent || along <= 0.0) {
    return measurement_update(belief, innovation, H, Eigen::MatrixXd::Constant(1, 1, r.variance + along),
                              RangeUpdate{});
  }
  const double a = g.dot(belief.covariance.topLeftCorner<2, 2>() * g);
  const double w = split_weight(a, r.variance, along, static_cast<double>(belief.mean.size()));
  if (w >= 1.0) return {};
  belief.covariance /= w;
  return measurement_update(belief, innovation, H, Eigen::MatrixXd::Constant(1, 1, r.variance + along / (1.0 - w)),
                            RangeUpdate{});
}

}  // namespace obs_track
