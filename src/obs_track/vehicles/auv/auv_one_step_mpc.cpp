#include "obs_track/vehicles/auv/auv_one_step_mpc.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

double auv_heave_rate(double z, double z_ref, double dt, double time_constant, double lo, double hi) {
  // -expm1(-x) = 1 - exp(-x), without the cancellation for a long time constant.
  const double fraction = -std::expm1(-dt / time_constant);
  return std::clamp((z_ref - z) * fraction / dt, lo, hi);
}

double auv_depth_reference(double target_depth, const AuvDepthParams& params) {
  return std::max(0.0, target_depth + params.depth_offset);
}

Eigen::VectorXd AuvOneStepMpc::command(const Feedback& fb, const InputBox& box) {
  // The unicycle's search reads the first four state entries and the first two box rows.
  const OneStepChoice horizontal = horizontal_.solve(fb, box);
  const double z_ref = auv_depth_reference(fb.target.depth, depth_);
  const double w = auv_heave_rate(fb.state[4], z_ref, dt_, depth_.depth_time_constant, box.lower[2], box.upper[2]);
  return Eigen::Vector3d(horizontal.u[0], horizontal.u[1], w);
}

}  // namespace obs_track
