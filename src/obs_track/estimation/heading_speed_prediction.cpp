#include "obs_track/estimation/heading_speed_prediction.hpp"

#include <unsupported/Eigen/AutoDiff>

#include "obs_track/vehicles/unicycle_kinematics.hpp"

namespace obs_track {

void predict_heading_speed_belief(Belief& belief, double accel, double turn_rate, double dt, double speed_max,
                                  const Eigen::MatrixXd& Q, const TargetState& now, const TargetState& next) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector4d>;
  Vector4<AD> s;
  for (int i = 0; i < 4; ++i) s[i] = AD(belief.mean[i], 4, i);
  const Vector4<AD> s1 = unicycle_step<AD>(s, accel, turn_rate, dt, speed_max);

  Eigen::Vector4d mean;
  Eigen::MatrixXd F(4, 4);
  for (int i = 0; i < 4; ++i) {
    mean[i] = s1[i].value();
    F.row(i) = s1[i].derivatives().transpose();
  }
  // The relative position also moves by the target's (known) displacement.
  mean.head<2>() -= next.position - now.position;
  belief.mean = mean;
  predict_covariance(belief, F, Q);
}

}  // namespace obs_track
