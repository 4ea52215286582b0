#pragma once
// The holonomic ROV of the BlueROV2 class (docs/model/rov.md): state
//   [x, y, z, psi, u, v, w, r]  (z the depth, positive down; u, v, w the body velocities surge,
//                                sway, heave; r the yaw rate),
// input [u_cmd, v_cmd, w_cmd, r_cmd], each velocity reached through a first-order response:
//   x' = u cos psi - v sin psi,  y' = u sin psi + v cos psi,  z' = w,  psi' = r,
//   u' = (u_cmd - u) / T_u,  v' = (v_cmd - v) / T_v,  w' = (w_cmd - w) / T_w,  r' = (r_cmd - r) / T_r.
// It measures [3D range to the target, depth, heading, yaw rate, u, v, w] (the last three a
// DVL's). The controller-side state (Feedback::state) is [x_r, y_r, psi, u, v, w, r, z]: the
// horizontal relative position (true or estimated), then heading, body velocities, yaw rate and
// depth as measured.

#include <Eigen/Core>

#include "obs_track/vehicles/relative_motion.hpp"
#include "obs_track/vehicles/rov/rov_params.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

// Indices of the controller-side state.
struct RovFeedbackIndex {
  enum : int { x_r = 0, y_r, psi, u, v, w, r, z, size };
};
// Indices of the measurement vector.
struct RovMeasurementIndex {
  enum : int { range = 0, depth, psi, r, u, v, w, size };
};

// e^(-h / T), the first-order response's decay over h, and its integral over the sample,
// int_0^h e^(-s / T) ds = T (1 - e^(-h / T)).
double rov_decay(double h, double time_constant);
double rov_decay_integral(double h, double time_constant);

// The heading over a held sample: psi(s) = psi0 + r_cmd s + (r0 - r_cmd) T_r (1 - e^(-s / T_r)).
double rov_heading_at(double s, double psi0, double r0, double r_cmd, double yaw_time_constant);

// The horizontal displacement over a held sample of length h, exactly affine in the body
// velocity at its start and the held horizontal commands:
//   delta = from_velocity [u0, v0] + from_command [u_cmd, v_cmd],
//   from_velocity = int_0^h R(psi(s)) diag(e^(-s/T_u), e^(-s/T_v)) ds,
//   from_command  = int_0^h R(psi(s)) diag(1 - e^(-s/T_u), 1 - e^(-s/T_v)) ds,
// psi(s) the heading above (it depends on r0 and r_cmd only). The integrals by Gauss-Legendre
// (4 points on each of 4 sub-intervals): the integrand is entire, and over 0.2 s with time
// constants down to 0.1 s the quadrature error is below 1e-15 m/(m/s).
struct RovHorizontalMaps {
  Eigen::Matrix2d from_velocity;
  Eigen::Matrix2d from_command;
};
RovHorizontalMaps rov_horizontal_maps(const RovParams& p, double psi0, double r0, double r_cmd, double h);

// The exact step of the plant state [x, y, z, psi, u, v, w, r] over h with u held.
Eigen::Matrix<double, 8, 1> rov_step(const RovParams& p, const Eigen::Matrix<double, 8, 1>& x, const Eigen::Vector4d& u,
                                     double h);

// The lower bound on w_cmd that keeps the depth at the end of a held sample of length h at or
// below the surface: z + w0 T_w (1 - e^(-h/T_w)) + w_cmd (h - T_w (1 - e^(-h/T_w))) >= 0.
double rov_surface_bound(const RovParams& p, double z, double w0, double h);

class Rov final : public Vehicle {
 public:
  explicit Rov(const RovParams& params) : params_(params) {}

  const RovParams& params() const { return params_; }

  const char* name() const override { return "rov"; }
  std::vector<std::string> state_names() const override { return {"x", "y", "z", "psi", "u", "v", "w", "r"}; }
  std::vector<std::string> input_names() const override { return {"u_cmd", "v_cmd", "w_cmd", "r_cmd"}; }
  std::vector<std::string> measurement_names() const override { return {"range", "depth", "psi", "r", "u", "v", "w"}; }
  Eigen::Index range_measurement() const override { return 0; }

  std::unique_ptr<Plant> make_plant() const override;

  Eigen::VectorXd measure(const Eigen::VectorXd& x, const TargetState& target) const override;
  RelativeKinematics relative(const Eigen::VectorXd& x, const TargetState& target) const override;
  Eigen::VectorXd feedback_state(const Eigen::Vector2d& relative_position,
                                 const Eigen::VectorXd& measurement) const override;
  // The command box, and the heave command kept from taking the measured depth above the surface
  // at the next sample (rov_surface_bound).
  InputBox input_box(const Feedback& feedback, double dt) const override;
  // sigma_min / sigma_max of the observability matrix of the EKF's model (state [x_r, y_r, u, v],
  // outputs the half squared range, its first Lie derivative and the DVL's u, v); docs/model/rov.md.
  double depth(const Eigen::VectorXd& x) const override { return x[2]; }
  double full_observability_inverse_condition(const Eigen::VectorXd& x, const TargetState& target,
                                              const Eigen::VectorXd& u) const override;

  // The relative motion at the controller-side state (vehicles/relative_motion.hpp): the
  // velocity is a state (no input moves it within the sample), the acceleration
  //   d/dt R(psi) [u, v] = R(psi) [(u_cmd - u) / T_u - r v, (v_cmd - v) / T_v + r u],
  //   d/dt w = (w_cmd - w) / T_w,
  // affine in the commands, r_cmd absent (the yaw rate is a state). The target's depth rate is 0.
  RelativeMotion relative_motion(const Feedback& feedback) const override;
  // min(surge_max / T_u, sway_max / T_v, heave_max / T_w): the deceleration each axis keeps,
  // commanded to full reverse, until its velocity toward the target is shed (docs/model/rov.md).
  std::optional<double> braking_deceleration(const Feedback&) const override;
  // vehicles/rov/rov_backup.hpp.
  std::unique_ptr<BackupModel> backup_model(const Feedback& feedback, BackupLaw law) const override;

 private:
  RovParams params_;
};

}  // namespace obs_track
