#include "obs_track/control/barriers/inverse_condition_barrier.hpp"

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/glider_relative_motion.hpp"
#include "obs_track/math/observability.hpp"

namespace obs_track {

InverseConditionRate unicycle_inverse_condition_rate(const Eigen::Vector4d& s, const TargetState& target) {
  const double xr = s[0], yr = s[1], cs = std::cos(s[2]), sn = std::sin(s[2]), v = s[3];
  const Eigen::Vector2d p(xr, yr);
  const Eigen::Vector2d vr = v * Eigen::Vector2d(cs, sn) - target.velocity;
  const double D = xr * vr.y() - yr * vr.x();
  const double F = p.squaredNorm() + vr.squaredNorm();
  InverseConditionRate out;
  if (F <= 0.0) return out;
  out.c = inverse_condition_number_2x2(xr, yr, vr.x(), vr.y());

  // D' and F', each as drift + gain . u.
  const double D_drift = -(xr * target.acceleration.y() - yr * target.acceleration.x());
  const Eigen::Vector2d D_gain(xr * sn - yr * cs, v * (xr * cs + yr * sn));
  const double F_drift = 2.0 * p.dot(vr) - 2.0 * vr.dot(target.acceleration);
  const Eigen::Vector2d F_gain(2.0 * vr.dot(Eigen::Vector2d(cs, sn)), 2.0 * v * vr.dot(Eigen::Vector2d(-sn, cs)));

  const double sign = D >= 0.0 ? 1.0 : -1.0;
  const double q = std::abs(D);
  const double c2 = out.c * out.c;
  const double dc_dg = (1.0 + c2) * (1.0 + c2) / std::max(1.0 - c2, 1e-6);
  // dg/dt = (sign D' F - q F') / F^2
  const double k = dc_dg / (F * F);
  out.drift = k * (sign * D_drift * F - q * F_drift);
  out.gain = k * (sign * D_gain * F - q * F_gain);
  return out;
}

BarrierCondition UnicycleInverseConditionBarrier::condition(const Feedback& fb) const {
  const InverseConditionRate r = unicycle_inverse_condition_rate(fb.state.head<4>(), fb.target);
  BarrierCondition c;
  c.value = r.c - threshold_;
  c.drift = r.drift + gamma_ * c.value;
  c.gain = r.gain;
  return c;
}

BarrierCondition GliderInverseConditionBarrier::condition(const Feedback& fb) const {
  const GliderRelativeMotion m = glider_relative_motion(model_, fb);
  const Eigen::Vector2d p = m.position.head<2>(), vr = m.velocity.head<2>();
  const double D = p.x() * vr.y() - p.y() * vr.x();
  const double F = p.squaredNorm() + vr.squaredNorm();
  const double c = F > 0.0 ? inverse_condition_number_2x2(p.x(), p.y(), vr.x(), vr.y()) : 0.0;
  const double value = c - threshold_;
  if (F <= 0.0) return glider_condition(m, value, gamma_ * value, Eigen::Vector3d::Zero());
  // dc/dt = k (sign(D) D' F - |D| F'), k = (dc/dg) / F^2, as for the unicycle (header); the
  // part of D' and F' in a_r is (-y_r, x_r) . a_r and 2 v_r . a_r, the rest is 2 p_r . v_r in F'.
  const double sign = D >= 0.0 ? 1.0 : -1.0;
  const double q = std::abs(D);
  const double c2 = c * c;
  const double k = (1.0 + c2) * (1.0 + c2) / std::max(1.0 - c2, 1e-6) / (F * F);
  const Eigen::Vector2d w = k * (sign * F * Eigen::Vector2d(-p.y(), p.x()) - 2.0 * q * vr);
  const double drift = -k * q * 2.0 * p.dot(vr) + gamma_ * value;
  return glider_condition(m, value, drift, Eigen::Vector3d(w.x(), w.y(), 0.0));
}

}  // namespace obs_track
