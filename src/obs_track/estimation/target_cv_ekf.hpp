#pragma once
// The target's EKF for estimation.unknown: target (docs/model/target-localization.md): state
// x_t = [q_x, q_y, v_x, v_y], the target's absolute position and velocity, constant-velocity
// model F = [I, dt I; 0, I] with Q = dt diag(process_variance_rate), and one measurement, the
// range from the tracker's known position p (with the known depth difference dz):
// rho = sqrt(||p - q||^2 + dz^2), H = [(q - p)^T / rho, 0, 0].
//
// The relative position the loop and the barriers read is p - q_hat: its covariance is q_hat's,
// the top-left block of P, as the estimator contract asks.

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/target_cv_params.hpp"

namespace obs_track {

class TargetCvEkf final : public CopyableEstimator<TargetCvEkf> {
 public:
  // `range_index`: where the vehicle's measurement vector has the range.
  TargetCvEkf(const TargetCvParams& params, Eigen::Index range_index);

  using Estimator::update;
  void update(const Eigen::VectorXd& measurement, const MeasurementContext& context) override;
  void predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) override;
  const Belief& belief() const override { return belief_; }
  void replace_belief(const Belief& belief) override { belief_ = belief; }
  Eigen::Vector2d relative_position() const override { return own_position_ - belief_.mean.head<2>(); }
  RelativeKinematics relative_kinematics(const TargetState& target) const override;
  std::vector<std::string> state_names() const override { return {"q_x", "q_y", "vq_x", "vq_y"}; }
  TargetState controller_target(const TargetState& communicated) const override;
  UpdateReport last_update() const override { return last_update_; }
  std::optional<Eigen::VectorXd> state_error(const Vehicle& vehicle, const Eigen::VectorXd& x,
                                             const TargetState& target) const override;

 private:
  Belief belief_;
  Eigen::Vector4d process_rate_;
  double range_variance_;
  Eigen::Index range_index_;
  UpdateReport last_update_;
  // The tracker's own motion at the last update (known: MeasurementContext).
  Eigen::Vector2d own_position_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d own_velocity_ = Eigen::Vector2d::Zero();
};

}  // namespace obs_track
