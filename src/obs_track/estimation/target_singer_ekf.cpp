#include "obs_track/estimation/target_singer_ekf.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include "obs_track/estimation/target_range_update.hpp"

namespace obs_track {

TargetSingerEkf::TargetSingerEkf(const TargetSingerParams& p, Eigen::Index range_index)
    : tau_(p.maneuver_time),
      intensity_(2.0 * p.acceleration_std * p.acceleration_std / p.maneuver_time),
      range_variance_(p.range_variance),
      range_index_(range_index) {
  belief_.mean = Eigen::VectorXd::Zero(6);
  belief_.mean << p.initial.position[0], p.initial.position[1], p.initial.velocity[0], p.initial.velocity[1], 0.0, 0.0;
  Eigen::VectorXd d(6);
  for (int i = 0; i < 6; ++i) d[i] = p.initial_variance[static_cast<std::size_t>(i)];
  belief_.covariance = d.asDiagonal();
}

// Van Loan: exp([[-A, G q G^T], [0, A^T]] dt) = [[., F^-1 Q], [0, F^T]] per axis.
void TargetSingerEkf::discretise(double dt) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A(0, 1) = 1.0;
  A(1, 2) = 1.0;
  A(2, 2) = -1.0 / tau_;
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  M.topLeftCorner<3, 3>() = -A * dt;
  M(2, 5) = intensity_ * dt;  // G q G^T: q at (a, a)
  M.bottomRightCorner<3, 3>() = A.transpose() * dt;
  const Eigen::Matrix<double, 6, 6> E = M.exp();
  const Eigen::Matrix3d F = E.bottomRightCorner<3, 3>().transpose();
  Eigen::Matrix3d Q = F * E.topRightCorner<3, 3>();
  Q = 0.5 * (Q + Q.transpose()).eval();
  // The state is [q_x, q_y, v_x, v_y, a_x, a_y]: axis i's (q, v, a) at (i, 2 + i, 4 + i).
  F_ = Eigen::MatrixXd::Zero(6, 6);
  Q_ = Eigen::MatrixXd::Zero(6, 6);
  for (int axis = 0; axis < 2; ++axis)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        F_(2 * r + axis, 2 * c + axis) = F(r, c);
        Q_(2 * r + axis, 2 * c + axis) = Q(r, c);
      }
  step_ = dt;
}

void TargetSingerEkf::update(const Eigen::VectorXd& y, const MeasurementContext& context) {
  own_position_ = context.own_position;
  own_velocity_ = context.own_velocity;
  last_update_ = target_range_update(belief_, y, range_index_, range_variance_, context);
}

void TargetSingerEkf::predict(const Eigen::VectorXd&, double dt, const TargetState&, const TargetState&) {
  if (dt != step_) discretise(dt);
  belief_.mean = (F_ * belief_.mean).eval();
  predict_covariance(belief_, F_, Q_);
}

RelativeKinematics TargetSingerEkf::relative_kinematics(const TargetState&) const {
  return {own_position_ - belief_.mean.head<2>(), own_velocity_ - belief_.mean.segment<2>(2)};
}

TargetState TargetSingerEkf::controller_target(const TargetState& communicated) const {
  TargetState t;
  t.position = belief_.mean.head<2>();
  t.velocity = belief_.mean.segment<2>(2);
  t.acceleration = belief_.mean.segment<2>(4);
  t.depth = communicated.depth;
  return t;
}

std::optional<Eigen::VectorXd> TargetSingerEkf::state_error(const Vehicle&, const Eigen::VectorXd&,
                                                            const TargetState& target) const {
  Eigen::VectorXd truth(6);
  truth << target.position, target.velocity, target.acceleration;
  return Eigen::VectorXd(belief_.mean - truth);
}

}  // namespace obs_track
