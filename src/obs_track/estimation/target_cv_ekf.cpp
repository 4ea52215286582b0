#include "obs_track/estimation/target_cv_ekf.hpp"

#include "obs_track/estimation/target_range_update.hpp"

#include <cmath>

namespace obs_track {

TargetCvEkf::TargetCvEkf(const TargetCvParams& p, Eigen::Index range_index)
    : range_variance_(p.range_variance), range_index_(range_index) {
  belief_.mean = Eigen::Vector4d(p.initial.position[0], p.initial.position[1], p.initial.velocity[0],
                                 p.initial.velocity[1]);
  belief_.covariance = Eigen::Vector4d(p.initial_variance[0], p.initial_variance[1], p.initial_variance[2],
                                       p.initial_variance[3])
                           .asDiagonal();
  process_rate_ = Eigen::Vector4d(p.process_variance_rate[0], p.process_variance_rate[1], p.process_variance_rate[2],
                                  p.process_variance_rate[3]);
}

void TargetCvEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  own_position_ = context.own_position;
  own_velocity_ = context.own_velocity;
  last_update_ = target_range_update(belief_, y, range_index_, range_variance_, context);
}

void TargetCvEkf::predict(const Eigen::VectorXd&, double dt, const TargetState&, const TargetState&) {
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  belief_.mean = (F * belief_.mean).eval();
  predict_covariance(belief_, F, Eigen::Matrix4d((dt * process_rate_).asDiagonal()));
}

RelativeKinematics TargetCvEkf::relative_kinematics(const TargetState&) const {
  return {own_position_ - belief_.mean.head<2>(), own_velocity_ - belief_.mean.tail<2>()};
}

TargetState TargetCvEkf::controller_target(const TargetState& communicated) const {
  TargetState t;
  t.position = belief_.mean.head<2>();
  t.velocity = belief_.mean.tail<2>();
  t.acceleration = Eigen::Vector2d::Zero();  // the model's: constant velocity
  t.depth = communicated.depth;              // known, as the range's depth difference
  return t;
}

std::optional<Eigen::VectorXd> TargetCvEkf::state_error(const Vehicle&, const Eigen::VectorXd&,
                                                        const TargetState& target) const {
  Eigen::VectorXd e(4);
  e << belief_.mean[0] - target.position.x(), belief_.mean[1] - target.position.y(),
      belief_.mean[2] - target.velocity.x(), belief_.mean[3] - target.velocity.y();
  return e;
}

}  // namespace obs_track
