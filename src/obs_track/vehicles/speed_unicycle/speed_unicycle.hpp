#pragma once
// A unicycle commanded in speed and turn rate, as a surface vessel or a survey AUV's autopilot
// takes them (docs/model/target-localization.md): state [x, y, psi, v], input [u = speed,
// r = turn rate], measurements [range, heading]. v is the speed held over the last sample (the
// plant sets it to u at each sample and keeps it); the controllers' state is [x_r, y_r, psi].
// The target-localization setup's tracker.
//
// Its relative motion (vehicles/relative_motion.hpp) has the input in the velocity,
// v_r = u (cos psi, sin psi) - v_ta, and the acceleration bilinear in it while it is held,
// a_r = u r (-sin psi, cos psi) - a_ta: the curvature terms.

#include "obs_track/vehicles/speed_unicycle/speed_unicycle_params.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

class SpeedUnicycle final : public Vehicle {
 public:
  explicit SpeedUnicycle(const SpeedUnicycleParams& params) : params_(params) {}

  const char* name() const override { return "speed_unicycle"; }
  std::vector<std::string> state_names() const override { return {"x", "y", "psi", "v"}; }
  std::vector<std::string> input_names() const override { return {"u", "r"}; }
  std::vector<std::string> measurement_names() const override { return {"range", "psi"}; }
  Eigen::Index range_measurement() const override { return 0; }

  std::unique_ptr<Plant> make_plant() const override;
  Eigen::VectorXd measure(const Eigen::VectorXd& x, const TargetState& target) const override;
  RelativeKinematics relative(const Eigen::VectorXd& x, const TargetState& target) const override;
  Eigen::VectorXd feedback_state(const Eigen::Vector2d& relative_position,
                                 const Eigen::VectorXd& measurement) const override;
  InputBox input_box(const Feedback& feedback, double dt) const override;
  RelativeMotion relative_motion(const Feedback& feedback) const override;
  // The inverse condition number of [p_r; v_r] at the held input: its O_p (paper Eq. 15).
  double full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                              const Eigen::VectorXd& u) const override;

 private:
  SpeedUnicycleParams params_;
};

}  // namespace obs_track
