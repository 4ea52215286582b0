#pragma once
// The planar unicycle of paper Eq. (18): state [x, y, psi, v], input [u1 = acceleration,
// u2 = turn rate]. The plant integrates the absolute position; everything observability-
// related uses the position relative to the target.

#include "obs_track/vehicles/unicycle/unicycle_params.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

class Unicycle final : public Vehicle {
 public:
  explicit Unicycle(const UnicycleParams& params) : params_(params) {}

  const UnicycleParams& params() const { return params_; }

  const char* name() const override { return "unicycle"; }
  std::vector<std::string> state_names() const override { return {"x", "y", "psi", "v"}; }
  std::vector<std::string> input_names() const override { return {"u1", "u2"}; }
  std::vector<std::string> measurement_names() const override { return {"range", "psi", "v"}; }
  Eigen::Index range_measurement() const override { return 0; }

  std::unique_ptr<Plant> make_plant() const override;

  Eigen::VectorXd measure(const Eigen::VectorXd& x, const TargetState& target) const override;
  RelativeKinematics relative(const Eigen::VectorXd& x, const TargetState& target) const override;
  Eigen::VectorXd feedback_state(const Eigen::Vector2d& relative_position,
                                 const Eigen::VectorXd& measurement) const override;
  InputBox input_box(const Feedback& feedback, double dt) const override;
  // Planar (z = 0) and affine in u: v_r = v (cos psi, sin psi) - v_ta does not depend on u,
  // a_r = u1 (cos psi, sin psi) + v u2 (-sin psi, cos psi) - a_ta.
  RelativeMotion relative_motion(const Feedback& feedback) const override;
  // accel_max: braking on the speed, reversing allowed; turning away is not counted.
  std::optional<double> braking_deceleration(const Feedback&) const override { return params_.accel_max; }
  // vehicles/unicycle/unicycle_backup.hpp.
  std::unique_ptr<BackupModel> backup_model(const Feedback& feedback, BackupLaw law) const override;
  double full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                              const Eigen::VectorXd& u) const override;

 private:
  UnicycleParams params_;
};

}  // namespace obs_track
