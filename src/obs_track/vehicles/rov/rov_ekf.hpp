#pragma once
// The ROV's EKF (docs/model/rov.md, "EKF"): state [x_r, y_r, u, v], the horizontal relative
// position and the horizontal body velocity (surge, sway); measurements [3D range, depth,
// heading, yaw rate, u, v, w] (vehicles/rov/rov.hpp), of which it updates on the range and the
// DVL's u, v.
//
// The velocity is estimated in the body frame: the DVL measures it there and the first-order
// response acts on it there (u' = (u_cmd - u) / T_u), so its prediction is linear and independent
// of the heading; the heading enters only the position's prediction, through R(psi).
//
// Heading and yaw rate are taken from the measurement of the last update (a compass and a gyro:
// not estimated). Over a held sample the heading's path is then known (rov_heading_at), and the
// exact step is linear in the state:
//   p(t + h) = p + D_v [u, v] + D_c [u_cmd, v_cmd] - (target's displacement),
//   [u, v](t + h) = [u_cmd, v_cmd] + diag(e_u, e_v) ([u, v] - [u_cmd, v_cmd]),
// D_v, D_c rov_horizontal_maps: the prediction is exact, F its matrix, Q = diag(process_std^2).
// The depth difference dz = z - z_ta is known at each update from the measured depth and the
// target's known depth, so the range model is sqrt(x_r^2 + y_r^2 + dz^2), whose Jacobian row is
// [x_r, y_r, 0, 0] / range; the depth sensor's noise adds (dz / range)^2 depth_std^2 to the
// range's variance to first order.

#include "obs_track/estimation/estimator.hpp"
#include "obs_track/estimation/teammate_range_update.hpp"
#include "obs_track/vehicles/rov/rov_params.hpp"

namespace obs_track {

class RovEkf final : public CopyableEstimator<RovEkf> {
 public:
  // `target_depth` is the target's depth at t = 0 and `heading` the heading there, for the first
  // update; the yaw rate starts at 0 (each update then takes both from its measurement).
  RovEkf(const RovEkfParams& params, const RovParams& vehicle, const Eigen::Vector4d& initial_mean, double heading,
         double target_depth);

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
  std::vector<std::string> state_names() const override { return {"x_r", "y_r", "u", "v"}; }
  // For the covariance barrier: the position-only model (estimation/position_covariance_model.hpp)
  // with this EKF's position process noise and range variance. An approximation for this EKF: it
  // leaves out the velocity block (the DVL holds it to about velocity_std, whose share of the
  // position's variance per sample is about (velocity_std dt)^2, 4e-6 m^2 at the defaults);
  // docs/model/rov.md.
  std::shared_ptr<const CovarianceModel> covariance_model(double dt) const override;
  // Under velocity_feedback: estimated, the controllers' surge and sway are this EKF's.
  Eigen::VectorXd controller_state(const Vehicle& vehicle, const Eigen::VectorXd& measurement) const override;

 private:
  UpdateReport last_update_;
  Belief belief_;
  RovParams vehicle_;
  Eigen::Matrix4d Q_;
  double range_var_, depth_var_, velocity_var_;
  double heading_, yaw_rate_;  // from the last update's measurement
  double target_depth_;        // the target's depth at the next update
  VelocityFeedback velocity_feedback_;
};

}  // namespace obs_track
