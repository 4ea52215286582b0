#pragma once
// The target's Singer-model EKF (docs/model/target-localization.md, "A second motion model"):
// state [q_x, q_y, v_x, v_y, a_x, a_y], each axis's acceleration a first-order Gauss-Markov
// process, a' = -a / tau + w, w white with intensity 2 sigma_a^2 / tau (so that a's stationary
// std is sigma_a). Per axis, x = (q, v, a), x' = A x + G w with A = [[0, 1, 0], [0, 0, 1],
// [0, 0, -1/tau]], G = (0, 0, 1): F = exp(A dt) and Q = int_0^dt exp(A s) G q G^T exp(A s)^T ds,
// both from one matrix exponential (Van Loan's method), computed once per step length. The range
// update is the constant-velocity filter's (estimation/target_range_update.hpp).

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/target_singer_params.hpp"

namespace obs_track {

class TargetSingerEkf final : public CopyableEstimator<TargetSingerEkf> {
 public:
  TargetSingerEkf(const TargetSingerParams& params, Eigen::Index range_index);

  using Estimator::update;
  void update(const Eigen::VectorXd& measurement, const MeasurementContext& context) override;
  void predict(const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next) override;
  const Belief& belief() const override { return belief_; }
  void replace_belief(const Belief& belief) override { belief_ = belief; }
  Eigen::Vector2d relative_position() const override { return own_position_ - belief_.mean.head<2>(); }
  RelativeKinematics relative_kinematics(const TargetState& target) const override;
  std::vector<std::string> state_names() const override { return {"q_x", "q_y", "vq_x", "vq_y", "aq_x", "aq_y"}; }
  TargetState controller_target(const TargetState& communicated) const override;
  UpdateReport last_update() const override { return last_update_; }
  std::optional<Eigen::VectorXd> state_error(const Vehicle& vehicle, const Eigen::VectorXd& x,
                                             const TargetState& target) const override;

 private:
  void discretise(double dt);
  Belief belief_;
  double tau_, intensity_, range_variance_;
  Eigen::Index range_index_;
  double step_ = -1.0;     // the dt F and Q are for
  Eigen::MatrixXd F_, Q_;  // 6 x 6
  UpdateReport last_update_;
  Eigen::Vector2d own_position_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d own_velocity_ = Eigen::Vector2d::Zero();
};

}  // namespace obs_track
