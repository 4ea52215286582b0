#pragma once
// The speed unicycle's own EKF for estimation.unknown: tracker: state [x_r, y_r, psi],
// measurements [range, heading]; prediction by the exact arc of the held speed and turn rate,
// the target's known displacement subtracted.

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/teammate_range_update.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle_params.hpp"

namespace obs_track {

class SpeedUnicycleEkf final : public CopyableEstimator<SpeedUnicycleEkf> {
 public:
  SpeedUnicycleEkf(const SpeedUnicycleEkfParams& params, const Eigen::Vector3d& initial_mean);

  using Estimator::update;
  void update(const Eigen::VectorXd& measurement, const MeasurementContext& context) override;
  void predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) override;
  const Belief& belief() const override { return belief_; }
  UpdateReport update_teammate_range(const TeammateRange& range) override {
    return teammate_range_update(belief_, range);
  }
  Eigen::Vector2d relative_position() const override { return belief_.mean.head<2>(); }
  RelativeKinematics relative_kinematics(const TargetState& target) const override;
  std::vector<std::string> state_names() const override { return {"x_r", "y_r", "psi"}; }
  UpdateReport last_update() const override { return last_update_; }

 private:
  Belief belief_;
  Eigen::MatrixXd Q_, R_;
  double speed_ = 0.0;  // the last applied speed, for the relative velocity
  UpdateReport last_update_;
};

}  // namespace obs_track
