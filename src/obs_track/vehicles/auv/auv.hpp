#pragma once
// The 3D kinematic AUV (docs/model/auv.md): state [x, y, z, psi, v] (z the depth, positive down),
// input [a = surge acceleration, r = yaw rate, w = heave rate dz/dt], each bounded, with
//   x' = v cos psi, y' = v sin psi, z' = w, psi' = r, v' = a   (|v| saturating at speed_max).
// Its horizontal motion is the unicycle's (paper Eq. 18) with (u1, u2) = (a, r); the depth is a
// commanded rate. It measures [3D range to the target, depth, heading, speed].
//
// The controller-side state (Feedback::state) is [x_r, y_r, psi, v, z]: the horizontal relative
// position (true or estimated), then heading, speed and depth as measured. Its first four entries
// are the unicycle's, so the horizontal parts (the one-step MPC's turn search, the observability
// matrix O_p) apply unchanged.

#include <Eigen/Core>

#include "obs_track/vehicles/auv/auv_params.hpp"
#include "obs_track/vehicles/relative_motion.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

template <class S>
using Vector5 = Eigen::Matrix<S, 5, 1>;

// Exact AUV motion over h with (a, r, w) held: the horizontal part is the unicycle's exact step
// (speed saturating at vmax), the depth moves by w h.
template <class S>
Vector5<S> auv_step(const Vector5<S>& s, double a, double r, double w, double h, double vmax) {
  const Vector4<S> horizontal(s[0], s[1], s[3], s[4]);
  const Vector4<S> next = unicycle_step<S>(horizontal, a, r, h, vmax);
  Vector5<S> out;
  out << next[0], next[1], s[2] + w * h, next[2], next[3];
  return out;
}

class Auv final : public Vehicle {
 public:
  explicit Auv(const AuvParams& params) : params_(params) {}

  const AuvParams& params() const { return params_; }

  const char* name() const override { return "auv"; }
  std::vector<std::string> state_names() const override { return {"x", "y", "z", "psi", "v"}; }
  std::vector<std::string> input_names() const override { return {"a", "r", "w"}; }
  std::vector<std::string> measurement_names() const override { return {"range", "depth", "psi", "v"}; }
  Eigen::Index range_measurement() const override { return 0; }

  std::unique_ptr<Plant> make_plant() const override;

  Eigen::VectorXd measure(const Eigen::VectorXd& x, const TargetState& target) const override;
  RelativeKinematics relative(const Eigen::VectorXd& x, const TargetState& target) const override;
  Eigen::VectorXd feedback_state(const Eigen::Vector2d& relative_position,
                                 const Eigen::VectorXd& measurement) const override;
  // [a, r, w]: surge acceleration with the speed rows (v + a dt within +-speed_max, as the
  // unicycle's), yaw rate, and heave rate kept from taking the measured depth above the surface.
  InputBox input_box(const Feedback& feedback, double dt) const override;
  // The horizontal O_p of the unicycle (paper Eq. 19) at the relative state: with the depth
  // difference measured, the 3D range's square has the same gradients in [x_r, y_r, psi, v] as
  // the horizontal one's, and so does its first Lie derivative.
  double depth(const Eigen::VectorXd& x) const override { return x[2]; }
  double full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                              const Eigen::VectorXd& u) const override;

  // The relative motion at the controller-side state (vehicles/relative_motion.hpp): horizontal
  // acceleration affine in (a, r), the depth difference's velocity w itself (velocity_gain), its
  // acceleration 0 while w is held. The target's depth rate is taken as 0 (TargetState has none).
  RelativeMotion relative_motion(const Feedback& feedback) const override;
  // accel_max: braking on the surge speed, reversing allowed; turning away is not counted, and
  // the heave needs none (dz/dt is commanded directly).
  std::optional<double> braking_deceleration(const Feedback&) const override { return params_.accel_max; }
  // vehicles/auv/auv_backup.hpp.
  std::unique_ptr<BackupModel> backup_model(const Feedback& feedback, BackupLaw law) const override;

 private:
  AuvParams params_;
};

}  // namespace obs_track
