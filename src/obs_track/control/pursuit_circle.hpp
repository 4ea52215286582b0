#pragma once
// Pursuit of a target on a circle about it (docs/model/target-localization.md, "Pursuit law"):
// the target-localization setup's spatial-temporal path following law for a vehicle commanded
// in speed and turn rate. The desired point p_d = q + r(gamma), r(gamma) = R (cos, sin)(gamma +
// phi), moves on a circle about the target q the vehicle sees (the estimate under output
// feedback), with p_d' = v_q + r'(gamma) omega; with R(psi) the body-to-world rotation and the
// body-frame error e = R(psi)^T (p - p_d) - epsilon, epsilon = (delta, 0):
//   (u, r) = Delta^{-1} (R(psi)^T p_d' - K e),  Delta = diag(1, -delta),
// which makes e' = -K e + r (e_y, -e_x) (the last term does no work). The path parameter gamma
// has its own second-order law, gamma'' = -k_z (gamma' - omega) + e^T R(psi)^T dr/dgamma, clamped,
// integrated by explicit Euler over the sample: the controller's state.
//
// The feedback state is [x_r, y_r, psi, ...] (relative position and heading, the vehicle's
// layout); the input [speed, turn rate]. The vehicle's box clips the result.

#include "obs_track/control/controller.hpp"
#include "obs_track/control/pursuit_circle_params.hpp"

namespace obs_track {

class PursuitCircle final : public NominalController {
 public:
  PursuitCircle(const PursuitCircleParams& params, double dt);
  const char* name() const override { return "pursuit_circle"; }
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;
  // ||(e_q, gamma' - omega)|| at the last command's gamma, with e_q the body-frame error against
  // the circle about the target of `truth` (the true relative state): the setup's pursuit error.
  double tracking_error(const Feedback& truth) const override;
  std::optional<double> path_parameter() const override { return gamma_; }
  std::optional<double> path_rate() const override { return gamma_rate_; }
  void set_rate_correction(double correction) override { rate_correction_ = correction; }

 private:
  Eigen::Vector2d body_error(const Feedback& feedback, double gamma) const;
  PursuitCircleParams p_;
  double dt_;
  double gamma_, gamma_rate_ = 0.0;
  double last_gamma_, last_gamma_rate_ = 0.0;  // the values the last command used
  double rate_correction_ = 0.0;               // v_c: the team's coordination term
  double last_rate_ = 0.0;                     // omega + v_c at the last command
};

}  // namespace obs_track
