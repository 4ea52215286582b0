#pragma once
// The range update of an estimator of the target (estimation.unknown: target), whatever its
// motion model: the state starts with the target's absolute position q, the tracker's position p
// and the depth difference dz are known (MeasurementContext), and
//   rho = sqrt(||q - p||^2 + dz^2),   H = [(q - p)^T / rho, 0, ..., 0].

#include "obs_track/estimation/estimator.hpp"

namespace obs_track {

UpdateReport target_range_update(Belief& belief, const Eigen::VectorXd& y, Eigen::Index range_index,
                                 double range_variance, const MeasurementContext& context);

}  // namespace obs_track
