#include "obs_track/vehicles/glider/glider_backstepping.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <numbers>

#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"

namespace obs_track {

namespace {

using Index = GliderFeedbackIndex;

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Two-step backstepping: with e2 = e' + ka e, e'' = -ka e' - kb e2 - e gives
// V' = -ka e^2 - kb e2^2 for V = e^2/2 + e2^2/2.
double desired_second_derivative(double e, double e_dot, double ka, double kb) {
  return -ka * e_dot - kb * (e_dot + ka * e) - e;
}

struct DepthPitchKinematics {
  double z_dot, z_ddot;          // depth rate and acceleration
  double theta_dot, theta_ddot;  // pitch rate and acceleration
};

// z' = r3^T v, z'' = (r3 x w)^T v + r3^T v'; theta' = c_phi w2 - s_phi w3 and its derivative
// (docs/model/glider.md, "Backstepping"), at the given body accelerations.
DepthPitchKinematics depth_pitch(const Eigen::Matrix3d& R, double roll, double pitch, const Eigen::Vector3d& v,
                                 const Eigen::Vector3d& w, const GliderAccelerations& acc) {
  const Eigen::Vector3d r3 = R.row(2).transpose();
  const double cphi = std::cos(roll), sphi = std::sin(roll), ttheta = std::tan(pitch);
  const double phi_dot = w[0] + sphi * ttheta * w[1] + cphi * ttheta * w[2];
  DepthPitchKinematics k;
  k.z_dot = r3.dot(v);
  k.z_ddot = r3.cross(w).dot(v) + r3.dot(acc.v_dot);
  k.theta_dot = cphi * w[1] - sphi * w[2];
  k.theta_ddot = -sphi * phi_dot * w[1] - cphi * phi_dot * w[2] + cphi * acc.omega_dot[1] - sphi * acc.omega_dot[2];
  return k;
}

}  // namespace

GliderBackstepping::GliderBackstepping(const GliderParams& model, const BacksteppingParams& gains, double dt,
                                       double initial_depth)
    : model_(model), k_(gains), dt_(dt),
      depth_ref_(std::clamp(initial_depth, gains.depth_top, gains.depth_bottom)) {}

void GliderBackstepping::advance_references(double depth) {
  // Switch the glide direction at the thresholds; the depth reference follows the same
  // triangle wave at depth_rate.
  if (descending_ && depth >= k_.depth_bottom) descending_ = false;
  if (!descending_ && depth <= k_.depth_top) descending_ = true;
  depth_ref_ += (descending_ ? 1.0 : -1.0) * k_.depth_rate * dt_;
  depth_ref_ = std::clamp(depth_ref_, k_.depth_top, k_.depth_bottom);
}

Eigen::VectorXd GliderBackstepping::command(const Feedback& fb, const InputBox& box) {
  const Eigen::VectorXd& s = fb.state;
  advance_references(s[Index::depth]);

  // Tracking errors in the target's path frame.
  const Eigen::Vector2d rel(s[Index::x_r], s[Index::y_r]);
  const Eigen::Vector2d vt = fb.target.velocity;
  const double psi_r = std::atan2(vt.y(), vt.x());
  const double e_a = std::cos(psi_r) * rel.x() + std::sin(psi_r) * rel.y();   // > 0: ahead
  const double e_c = -std::sin(psi_r) * rel.x() + std::cos(psi_r) * rel.y();

  // Tail: course angle through the quasi-steady turn gain; pursuit when the target is behind.
  const Eigen::Matrix3d R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  const Eigen::Vector2d vh = (R * s.segment<3>(Index::v1)).head<2>();
  const double chi = std::atan2(vh.y(), vh.x());
  const double chi_d = e_a > k_.lookahead ? std::atan2(-rel.y(), -rel.x()) : psi_r - std::atan(e_c / k_.lookahead);
  const double eta = wrap(chi - chi_d);
  const double speed_h = std::max(vh.norm(), 0.05);  // the glider never hovers; guard the gain
  const double delta = std::clamp(-k_.k_eta * eta / (k_.turn_gain * speed_h), box.lower[2], box.upper[2]);
  const Eigen::Vector2d vertical = depth_pitch_inputs(fb, box, delta);
  return Eigen::Vector3d(vertical[0], vertical[1], delta);
}

Eigen::Vector2d GliderBackstepping::depth_pitch_inputs(const Feedback& fb, const InputBox& box, double delta) const {
  const Eigen::VectorXd& s = fb.state;
  const double roll = s[Index::roll], pitch = s[Index::pitch], yaw = s[Index::yaw];
  const Eigen::Vector3d v = s.segment<3>(Index::v1), w = s.segment<3>(Index::w1);
  const Eigen::Matrix3d R = rotation_from_euler(roll, pitch, yaw);
  const Eigen::Vector2d rel(s[Index::x_r], s[Index::y_r]);
  const double depth = s[Index::depth];
  const Eigen::Vector2d vt = fb.target.velocity;
  const double psi_r = std::atan2(vt.y(), vt.x());
  const double e_a = std::cos(psi_r) * rel.x() + std::sin(psi_r) * rel.y();

  // Depth and pitch: second derivatives at (m0, r_p1) = 0 with the chosen tail angle, then the
  // diagonal input matrix B (docs/model/glider.md, "Backstepping").
  const GliderAccelerations acc0 = glider_accelerations(model_, R, v, w, GliderInput{0.0, 0.0, delta});
  const DepthPitchKinematics k0 = depth_pitch(R, roll, pitch, v, w, acc0);
  const Eigen::Vector3d r3 = R.row(2).transpose();
  const auto& m = model_.mass;
  const double b_depth = model_.g * (r3[0] * r3[0] / m[0] + r3[1] * r3[1] / m[1] + r3[2] * r3[2] / m[2]);
  const double cphi = std::cos(roll), sphi = std::sin(roll);
  const double b_pitch = -model_.movable_mass * model_.g * std::cos(pitch) *
                         (cphi * cphi / model_.inertia[1] + sphi * sphi / model_.inertia[2]);

  const double z_rate_ref = descending_ ? k_.depth_rate : -k_.depth_rate;
  // The paper's reference (Section IV-D), z_d = z, leaves no depth error: the depth law only
  // holds the glide's sink or climb rate, whose sign the pitch switch sets. (z_d = z with
  // z_d' = z' as well would leave the depth law nothing to do but hold z'' = 0, which keeps
  // the glider sinking through the bottom switch, so the rate is the switch's.)
  const double e_z = k_.depth_reference == DepthReference::current ? 0.0 : depth - depth_ref_;
  const double z_ddot_des = desired_second_derivative(e_z, k0.z_dot - z_rate_ref, k_.k_z, k_.k_1);

  const double theta_d = descending_ ? -k_.pitch_ref : k_.pitch_ref;
  const double theta_r = theta_d + (theta_d < 0 ? -1.0 : 1.0) * k_.c * std::tanh(k_.k_o * e_a);
  // theta_r varies slowly next to the pitch loop (gains 4, 4): its rate is neglected.
  const double theta_ddot_des = desired_second_derivative(pitch - theta_r, k0.theta_dot, k_.k_xi, k_.k_3);

  const double m0 = std::clamp((z_ddot_des - k0.z_ddot) / b_depth, box.lower[0], box.upper[0]);
  const double rp1 = std::clamp((theta_ddot_des - k0.theta_ddot) / b_pitch, box.lower[1], box.upper[1]);
  return Eigen::Vector2d(m0, rp1);
}

// The spelling of the key's values in scenario files.
const char* to_string(DepthReference reference) {
  switch (reference) {
    case DepthReference::current: return "current";
    case DepthReference::triangle: return "triangle";
  }
  return "?";
}

}  // namespace obs_track
