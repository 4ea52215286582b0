#pragma once
// The AUV's nominal tracker (docs/model/auv.md, "Controller"): the paper's one-step MPC
// (Sec. IV-B) with a depth channel. The horizontal inputs (a, r) minimise the predicted squared
// horizontal tracking error ||tau_e(t + dt)||^2 exactly as the unicycle's one-step MPC does
// (control/one_step_mpc.hpp: the AUV's horizontal motion is the unicycle's); the heave
// rate w does not move the horizontal position, so the problem splits and w minimises the depth
// channel's own one-step cost
//   (z(t + dt) - z_aim)^2,  z(t + dt) = z + w dt,
//   z_aim = z_ref + (z - z_ref) exp(-dt / T),  z_ref = max(0, z_ta + depth_offset),
// i.e. it aims at the point a first-order approach to the reference with time constant T reaches
// after one sample. The minimiser over the box row [w_lo, w_hi] is the clamp
//   w = clamp((z_ref - z) (1 - exp(-dt / T)) / dt, w_lo, w_hi).
// (T -> 0 is the deadbeat one-step MPC w = (z_ref - z) / dt; a finite T keeps the depth sensor's
// noise, divided by dt, out of the heave command.)

#include "obs_track/control/controller.hpp"
#include "obs_track/control/one_step_mpc.hpp"
#include "obs_track/vehicles/auv/auv_params.hpp"

namespace obs_track {

// The depth channel alone: the heave rate at depth z for the reference z_ref, within [lo, hi].
double auv_heave_rate(double z, double z_ref, double dt, double time_constant, double lo, double hi);

// The depth reference for a target at `target_depth`: target_depth + offset, kept at or below the surface.
double auv_depth_reference(double target_depth, const AuvDepthParams& params);

class AuvOneStepMpc final : public NominalController {
 public:
  AuvOneStepMpc(const OneStepMpcParams& horizontal, const AuvDepthParams& depth, double dt)
      : horizontal_(horizontal, dt), depth_(depth), dt_(dt) {}
  const char* name() const override { return "one_step_mpc"; }
  // At the AUV's controller-side state [x_r, y_r, psi, v, z] and its box [a, r, w].
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;

 private:
  OneStepMpc horizontal_;
  AuvDepthParams depth_;
  double dt_;
};

}  // namespace obs_track
