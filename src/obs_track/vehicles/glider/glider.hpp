#pragma once
// The gliding robotic fish as a Vehicle (docs/model/glider.md, paper Section IV-C): the plant
// integrates the 18-number state of glider_model.hpp (absolute position, R row-major, body
// velocity, body rate) with the inputs u = [m0, r_p1, delta] held over each sample.
//
// With the optional actuator slew limits (GliderParams::actuators.slew_limits), the plant state
// has 21 numbers: those 18, then the actual m0, r_p1 and delta, each following its held command
// through x_a' = sat_{+-rate}(gain (c - x_a)); the model's dynamics use the actual values. The
// actuator positions are not measured, so measure, feedback_state and everything downstream are
// the same for both sizes (they read the first 18 numbers only); the controllers still command
// u = [m0, r_p1, delta]. The dynamic tail term (docs/model/glider.md, "Tail terms") stays omitted (its constants
// are unpublished).

#include <Eigen/Core>

#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_params.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

class Glider final : public Vehicle {
 public:
  explicit Glider(const GliderParams& params) : params_(params) {}

  const GliderParams& params() const { return params_; }

  const char* name() const override { return "glider"; }
  // The 18 of glider_model.hpp, then m0_act, rp1_act, delta_act with slew limits on.
  std::vector<std::string> state_names() const override;
  int state_size() const { return glider_state_size(params_); }
  std::vector<std::string> input_names() const override { return {"m0", "rp1", "delta"}; }
  std::vector<std::string> measurement_names() const override {
    return {"range", "depth", "roll", "pitch", "yaw", "v1", "v2", "v3", "w1", "w2", "w3"};
  }
  Eigen::Index range_measurement() const override { return 0; }

  // hold(u) with u = [m0, r_p1, delta] (the commands, with slew limits on); rhs =
  // glider_derivative at the held (or the actual) inputs, plus the actuator servos; no events;
  // end_segment re-orthonormalises R in place (the integrator calls it after every sample).
  std::unique_ptr<Plant> make_plant() const override;

  Eigen::VectorXd measure(const Eigen::VectorXd& x, const TargetState& target) const override;
  // Paper Eq. (22): horizontal relative position and horizontal relative velocity (R v)_xy - v_ta.
  RelativeKinematics relative(const Eigen::VectorXd& x, const TargetState& target) const override;
  Eigen::VectorXd feedback_state(const Eigen::Vector2d& relative_position,
                                 const Eigen::VectorXd& measurement) const override;
  // The fixed box |m0| <= m0_max, |r_p1| <= rp1_max, |delta| <= delta_max (docs/model/glider.md,
  // "Inputs and actuators").
  InputBox input_box(const Feedback& feedback, double dt) const override;
  // Exact: linear in m0, quadratic in delta, free of r_p1 (vehicles/glider/glider_relative_motion.hpp).
  RelativeMotion relative_motion(const Feedback& feedback) const override;
  // The quasi-steady turn of the tail angle (glider_steady_turn_motion).
  std::optional<RelativeMotion> steady_turn_motion(const Feedback& feedback, double turn_gain) const override;
  // Measured on the model at the input limits (vehicles/glider/glider_braking.hpp), the same at every
  // state: the worst steady glide's best braking deceleration.
  std::optional<double> braking_deceleration(const Feedback& feedback) const override;
  // vehicles/glider/glider_backup.hpp.
  std::unique_ptr<BackupModel> backup_model(const Feedback& feedback, BackupLaw law) const override;
  // roll, pitch, yaw (rad, from R), speed V (m/s) and angle of attack alpha (rad) of the true state.
  std::vector<std::string> derived_names() const override { return {"roll", "pitch", "yaw", "speed", "alpha"}; }
  Eigen::VectorXd derived(const Eigen::VectorXd& x) const override;
  double depth(const Eigen::VectorXd& x) const override;
  double full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                              const Eigen::VectorXd& u) const override;

 private:
  GliderParams params_;
};

}  // namespace obs_track
