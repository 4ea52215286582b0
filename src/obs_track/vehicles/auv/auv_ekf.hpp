#pragma once
// The AUV's EKF (docs/model/auv.md, "EKF"): state [x_r, y_r, psi, v], the horizontal relative
// position, heading and speed; measurements [3D range, depth, heading, speed].
//
// The depth is not estimated: the depth difference dz = z - z_ta is known at every update from
// the measured depth and the target's known depth, so the range model is
//   range = sqrt(x_r^2 + y_r^2 + dz^2),
// a function of the horizontal state with dz a known parameter. The depth sensor's noise enters
// through dz: to first order it adds (dz / range)^2 depth_std^2 to the range's variance.
// The prediction is the unicycle's exact step with (a, r): the heave rate does not move the state.
// When |dz| dominates the range, the range says little about the horizontal position
// (d range / d x_r = x_r / range): the 3D geometry, not the filter, limits the estimate then.

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/teammate_range_update.hpp"
#include "obs_track/vehicles/auv/auv_params.hpp"

namespace obs_track {

class AuvEkf final : public CopyableEstimator<AuvEkf> {
 public:
  // `target_depth` is the target's depth at t = 0, for the first update; each prediction then
  // takes the target's depth at the next sample from its `next` state.
  AuvEkf(const AuvEkfParams& params, double speed_max, const Eigen::Vector4d& initial_mean, double target_depth);

  using Estimator::update;
  void update(const Eigen::VectorXd& measurement, const MeasurementContext& context) override;
  UpdateReport last_update() const override { return last_update_; }
  void predict(const Eigen::VectorXd& u, double dt, const TargetState& now,
               const TargetState& next) override;
  const Belief& belief() const override { return belief_; }
  UpdateReport update_teammate_range(const TeammateRange& range) override {
    return teammate_range_update(belief_, range);
  }
  Eigen::Vector2d relative_position() const override { return belief_.mean.head<2>(); }
  RelativeKinematics relative_kinematics(const TargetState& target) const override;
  std::vector<std::string> state_names() const override { return {"x_r", "y_r", "psi", "v"}; }
  // For the covariance barrier: an EKF on position, heading and speed with the 3D range (the
  // relative depth from the vehicle's relative motion); the depth sensor's share of the range's
  // variance, which changes with dz, is left out of the model's R (it is small beside range_std).
  std::shared_ptr<const CovarianceModel> covariance_model(double dt) const override;

 private:
  UpdateReport last_update_;
  Belief belief_;
  Eigen::MatrixXd Q_;
  Eigen::Vector3d range_heading_speed_var_;  // R's diagonal without the depth's share
  double depth_var_;
  double speed_max_;
  double target_depth_;  // the target's depth at the next update
};

}  // namespace obs_track
