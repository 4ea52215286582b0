#pragma once
// EKF for the unicycle (docs/model/estimation.md, "Unicycle EKF"): state [x_r, y_r, psi, v], measurements
// [range, heading, speed]; prediction by the exact unicycle step with the applied input.

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/teammate_range_update.hpp"
#include "obs_track/vehicles/unicycle/unicycle_ekf_params.hpp"

namespace obs_track {

class UnicycleEkf final : public CopyableEstimator<UnicycleEkf> {
 public:
  UnicycleEkf(const EkfParams& params, double speed_max, const Eigen::Vector4d& initial_mean);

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
  // The heading-speed model with a 2D range; the unicycle's inputs set v' = u1 and psi' = u2.
  std::shared_ptr<const CovarianceModel> covariance_model(double dt) const override;

 private:
  UpdateReport last_update_;
  Belief belief_;
  Eigen::MatrixXd Q_, R_;
  double speed_max_;
};

}  // namespace obs_track
