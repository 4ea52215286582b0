#include "obs_track/estimation/target_range_update.hpp"

#include <cmath>

namespace obs_track {

UpdateReport target_range_update(Belief& belief, const Eigen::VectorXd& y, Eigen::Index range_index,
                                 double range_variance, const MeasurementContext& context) {
  if (!context.range.fresh) return {};
  const Eigen::Vector2d d = belief.mean.head<2>() - context.own_position;  // q - p
  const double dz = context.depth_difference;
  const double range = std::sqrt(d.squaredNorm() + dz * dz);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(1, belief.mean.size());
  if (range > 0.0) {
    H(0, 0) = d.x() / range;
    H(0, 1) = d.y() / range;
  }
  const Eigen::VectorXd innovation = Eigen::VectorXd::Constant(1, y[range_index] - range);
  return measurement_update(belief, innovation, H, Eigen::MatrixXd::Constant(1, 1, range_variance), context.range);
}

}  // namespace obs_track
