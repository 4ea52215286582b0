#pragma once
// The glider's baseline tracking controller (docs/model/glider.md, "Backstepping": our reconstruction of the
// published backstepping law, which is not available):
// - depth and pitch each by two-step backstepping; both second derivatives are affine in
//   (m0, r_p1) at a fixed tail angle, with a diagonal input matrix, so each is solved directly;
// - the pitch error is modified by the along-track error (theta_r = theta_d + sgn(theta_d) c
//   tanh(k_o e_a)): the glide steepens when ahead, flattens when behind;
// - the tail steers the course angle through the quasi-steady turn gain (psi_dot ~ G V_h delta);
// - pursuit (course straight at the target) once the target is more than Delta behind.
// The pitch reference switches sign at the depth thresholds. The depth reference is either a
// triangle wave between them (held as controller state) or, as in the paper (Section IV-D),
// the current depth: z_d = z (BacksteppingParams::depth_reference).

#include "obs_track/control/controller.hpp"
#include "obs_track/vehicles/glider/glider_params.hpp"
#include "obs_track/vehicles/glider/glider_backstepping_params.hpp"

namespace obs_track {

class GliderBackstepping final : public NominalController {
 public:
  GliderBackstepping(const GliderParams& model, const BacksteppingParams& gains, double dt, double initial_depth);
  const char* name() const override { return "backstepping"; }
  // Advances the depth and pitch references by one sample, then applies the law.
  Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) override;

  // The depth and pitch channels alone, [m0, r_p1], for a given tail angle and the references
  // as they stand (the last command advanced them). The observability MPC uses them.
  Eigen::Vector2d depth_pitch_inputs(const Feedback& feedback, const InputBox& box, double delta) const;

 private:
  void advance_references(double depth);

  GliderParams model_;
  BacksteppingParams k_;
  double dt_;
  bool descending_ = true;
  double depth_ref_;
};

}  // namespace obs_track
