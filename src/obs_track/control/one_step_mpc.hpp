#pragma once
// The paper's nominal unicycle controller (Sec. IV-B): a one-step MPC that minimises the
// predicted squared tracking error ||tau_e(t + dt)||^2. The prediction integrates the unicycle
// exactly over the held step (with forward Euler the next position would not depend on u at
// all); the target is predicted to move by v_ta dt.
//
// For a fixed turn rate w the next position is affine in u1 (p1 = p0 + v I0(w) + u1 I1(w)), so
// the cost is quadratic in u1 and its box-constrained minimiser is a clamp. The remaining
// 1-D problem in w is solved by a grid and a refinement of the best bracket (golden-section or
// Brent, controller.one_step_mpc.turn_rate_search).

#include "obs_track/control/controller.hpp"
#include "obs_track/control/one_step_mpc_params.hpp"

namespace obs_track {

struct OneStepPrediction {
  Eigen::Vector2d offset;     // predicted relative position at t + dt for u1 = 0
  Eigen::Vector2d direction;  // its derivative with respect to u1
};

// The next relative position as an affine function of u1, at heading psi, speed v, turn rate w.
OneStepPrediction predict_one_step(const Eigen::Vector2d& relative_position, double psi, double v,
                                   double w, double dt, const Eigen::Vector2d& target_velocity);

struct OneStepChoice {
  Eigen::Vector2d u;
  double cost = 0.0;
};

// The optimal u1 for a fixed w (clamped to [u1_lo, u1_hi]) and its cost.
OneStepChoice best_acceleration(const OneStepPrediction& p, double w, double u1_lo, double u1_hi);

class OneStepMpc final : public NominalController {
 public:
  OneStepMpc(const OneStepMpcParams& params, double dt) : params_(params), dt_(dt) {}
  const char* name() const override { return "one_step_mpc"; }
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;

  OneStepChoice solve(const Feedback& feedback, const InputBox& box) const;

 private:
  OneStepMpcParams params_;
  double dt_;
};

}  // namespace obs_track
