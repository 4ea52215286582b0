#pragma once
// The ROV's nominal tracker (docs/model/rov.md, "Controller"): the paper's one-step MPC
// (Sec. IV-B) on the holonomic ROV, with a heading and a depth channel beside it.
//
// - Yaw rate: the heading is held at the start's, psi_ref = initial.heading, approached along a
//   first-order path with time constant T_psi: r_cmd = clamp(wrap(psi_ref - psi) (1 - e^(-dt/T_psi)) / dt).
// - Surge and sway: with r_cmd chosen, the heading's path over the sample is known, and the
//   predicted relative position after one held sample is exactly affine in (u_cmd, v_cmd)
//   (rov_horizontal_maps):
//     tau_e(t + dt) = tau_e + D_v [u, v] + D_c [u_cmd, v_cmd] - (v_ta dt + a_ta dt^2 / 2),
//   so min ||tau_e(t + dt)||^2 over the box is a 2-variable box-constrained least-squares
//   problem, solved exactly (rov_box_least_squares): the unconstrained minimiser if it is in the
//   box, else the best of the four edges' clamped minimisers.
// - Heave: the AUV's depth channel with the heave speed commanded: the reference is
//   z_ref = max(0, z_ta + depth_offset), approached along a first-order path with time constant
//   T_z: w_cmd = clamp((z_ref - z) (1 - e^(-dt/T_z)) / dt).
// Driven straight at the target, this is the tracker whose output feedback the paper shows
// losing observability.

#include <Eigen/Core>

#include "obs_track/control/controller.hpp"
#include "obs_track/vehicles/rov/rov_params.hpp"

namespace obs_track {

// argmin ||A c + b||^2 over lo <= c <= hi (2 variables), exactly: A invertible or not.
Eigen::Vector2d rov_box_least_squares(const Eigen::Matrix2d& A, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                                      const Eigen::Vector2d& hi);

// The first-order channel's command: (reference - value) (1 - e^(-dt / T)) / dt within [lo, hi].
double rov_channel_command(double error, double dt, double time_constant, double lo, double hi);

class RovOneStepMpc final : public NominalController {
 public:
  RovOneStepMpc(const RovParams& vehicle, const RovTrackParams& track, double heading_reference, double dt)
      : vehicle_(vehicle), track_(track), heading_reference_(heading_reference), dt_(dt) {}
  const char* name() const override { return "one_step_mpc"; }
  // At the ROV's controller-side state [x_r, y_r, psi, u, v, w, r, z] and its box [u, v, w, r]_cmd.
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;

 private:
  RovParams vehicle_;
  RovTrackParams track_;
  double heading_reference_;
  double dt_;
};

}  // namespace obs_track
