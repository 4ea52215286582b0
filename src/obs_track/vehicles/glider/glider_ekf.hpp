#pragma once
// EKF of the glider's horizontal position relative to the target (docs/model/estimation.md,
// "Glider EKF"): depth,
// attitude and body velocities are measured, so only (x_r, y_r) is estimated, from the 3D range.
// The prediction integrates the measured horizontal velocity R(attitude) v by the trapezoid rule
// over the step, which needs the measurement at both ends; it is therefore applied when the
// next measurement arrives, just before that measurement's range update.

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/teammate_range_update.hpp"
#include "obs_track/vehicles/glider/glider_ekf_params.hpp"

namespace obs_track {

class GliderEkf final : public CopyableEstimator<GliderEkf> {
 public:
  GliderEkf(const GliderEkfParams& params, const Eigen::Vector2d& initial_mean, double target_depth);

  using Estimator::update;
  void update(const Eigen::VectorXd& measurement, const MeasurementContext& context) override;
  UpdateReport last_update() const override { return last_update_; }
  void predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) override;
  const Belief& belief() const override { return belief_; }
  UpdateReport update_teammate_range(const TeammateRange& range) override {
    return teammate_range_update(belief_, range);
  }
  Eigen::Vector2d relative_position() const override { return belief_.mean.head<2>(); }
  RelativeKinematics relative_kinematics(const TargetState& target) const override;
  std::vector<std::string> state_names() const override { return {"x_r", "y_r"}; }
  // The position-only model (position_covariance_model.hpp).
  std::shared_ptr<const CovarianceModel> covariance_model(double dt) const override;

  // Horizontal inertial velocity R(roll, pitch, yaw) v from a glider measurement vector.
  static Eigen::Vector2d measured_horizontal_velocity(const Eigen::VectorXd& measurement);

 private:
  UpdateReport last_update_;
  Belief belief_;
  double process_var_, range_var_, target_depth_;
  Eigen::Vector2d last_velocity_ = Eigen::Vector2d::Zero();
  bool have_last_ = false;
  bool pending_ = false;  // a predict() is waiting for the next measurement
  double pending_dt_ = 0.0;
  Eigen::Vector2d pending_target_shift_ = Eigen::Vector2d::Zero();
};

}  // namespace obs_track
