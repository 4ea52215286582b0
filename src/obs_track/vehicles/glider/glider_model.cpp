#include "obs_track/vehicles/glider/glider_model.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

// hat(w) a = w x a.
Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

// Velocity (flow) frame to body (docs/model/glider.md, "Hydrodynamics"). Entry (3,3) is c_alpha:
// some public versions of this matrix print c_beta there, a typo. With
// c_alpha the columns are orthonormal and the first column is v / V.
Eigen::Matrix3d rotation_body_from_flow(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  Eigen::Matrix3d r;
  r << ca * cb, -ca * sb, -sa,  //
      sb, cb, 0.0,              //
      sa * cb, -sa * sb, ca;
  return r;
}

// |x| with its corner rounded inside (-eps, eps): exactly |x| outside, inside the even quartic
// that meets it with equal value, slope and curvature at |x| = eps (so C2), 3 eps / 8 at 0.
double soft_abs(double x, double eps) {
  if (std::abs(x) >= eps) return std::abs(x);
  const double s = x * x / (eps * eps);
  return eps * (3.0 / 8.0 + s * (3.0 / 4.0 - s / 8.0));
}

}  // namespace

GliderState unpack_glider_state(const double* x) {
  GliderState s;
  s.position = Eigen::Vector3d(x[0], x[1], x[2]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.rotation(i, j) = x[3 + 3 * i + j];
  s.velocity = Eigen::Vector3d(x[12], x[13], x[14]);
  s.rate = Eigen::Vector3d(x[15], x[16], x[17]);
  return s;
}

void pack_glider_state(const GliderState& s, double* x) {
  for (int i = 0; i < 3; ++i) x[i] = s.position[i];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) x[3 + 3 * i + j] = s.rotation(i, j);
  for (int i = 0; i < 3; ++i) x[12 + i] = s.velocity[i];
  for (int i = 0; i < 3; ++i) x[15 + i] = s.rate[i];
}

int glider_state_size(const GliderParams& p) {
  return p.actuators.slew_limits ? kGliderStateSizeWithActuators : kGliderStateSize;
}

GliderInput unpack_glider_actuators(const double* x) {
  return {x[kGliderActuatorOffset], x[kGliderActuatorOffset + 1], x[kGliderActuatorOffset + 2]};
}

void pack_glider_actuators(const GliderInput& a, double* x) {
  x[kGliderActuatorOffset] = a.m0;
  x[kGliderActuatorOffset + 1] = a.rp1;
  x[kGliderActuatorOffset + 2] = a.delta;
}

double actuator_servo_rate(double gain, double rate_limit, double command, double actual) {
  return std::clamp(gain * (command - actual), -rate_limit, rate_limit);
}

GliderInput actuator_derivative(const GliderParams::GliderActuators& a, const GliderInput& command,
                                const GliderInput& actual) {
  return {actuator_servo_rate(a.gain, a.pump_rate, command.m0, actual.m0),
          actuator_servo_rate(a.gain, a.mass_rate, command.rp1, actual.rp1),
          actuator_servo_rate(a.gain, a.tail_rate, command.delta, actual.delta)};
}

Eigen::Matrix3d rotation_from_euler(double roll, double pitch, double yaw) {
  const double cf = std::cos(roll), sf = std::sin(roll);
  const double ct = std::cos(pitch), st = std::sin(pitch);
  const double cp = std::cos(yaw), sp = std::sin(yaw);
  // Rz(psi) Ry(theta) Rx(phi) written out (docs/model/glider.md, "Frames and state"). Not built
  // from the elementary rotations: one public helper multiplies them in the wrong order.
  Eigen::Matrix3d r;
  r << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return r;
}

Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R) {
  // Third row [-s_theta, c_theta s_phi, c_theta c_phi]; first column c_theta [c_psi, s_psi].
  const double pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw);
}

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& R) {
  // Polar factor U V^T of R = U S V^T: the rotation nearest to R in the Frobenius norm. The
  // drift is tiny, so det(U V^T) = +1; the sign fix only guards a degenerate input.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

FlowAngles flow_angles(const Eigen::Vector3d& v) {
  FlowAngles f;
  f.speed = v.norm();
  f.alpha = std::atan2(v.z(), v.x());
  // beta = 0 at V = 0, as in the group's code (docs/model/glider.md, "Integration").
  f.beta = f.speed > 0.0 ? std::asin(std::clamp(v.y() / f.speed, -1.0, 1.0)) : 0.0;
  return f;
}

FlowFrame regularised_flow(const Eigen::Vector3d& v, double scale) {
  FlowFrame f;
  if (scale <= 0.0 || v.x() >= scale) {
    // Off, or forward flow: the plain angles, computed exactly as they always were (the
    // regularised formulas below equal them for v1 >= scale, so forward glides do not move).
    const FlowAngles a = flow_angles(v);
    f.speed = a.speed;
    f.alpha = a.alpha;
    f.beta = a.beta;
    f.body_from_flow = rotation_body_from_flow(a.alpha, a.beta);
    return f;
  }
  // Stall, pure sideslip, reversed flow (docs/model/glider.md, "Zero and reversed flow"). The
  // in-plane speed w = |(v1, v3)| and |v1| are rounded below `scale`, so that nothing divides
  // by zero or jumps: alpha = atan2(v3, |v1|~) is the plain angle for v1 >= scale and its mirror
  // image pi - alpha in reversed flow (the small-angle coefficients are evaluated where they
  // were fitted, not at alpha ~ 180 deg); the frame's columns keep the flow's true direction.
  const double w = std::hypot(v.x(), v.z());
  const double w_r = soft_abs(w, scale);
  const double speed_r = std::hypot(w_r, v.y());
  const double ca = v.x() / w_r, sa = v.z() / w_r, cb = w_r / speed_r, sb = v.y() / speed_r;
  f.speed = v.norm();
  f.alpha = std::atan2(v.z(), soft_abs(v.x(), scale));
  f.beta = std::atan2(v.y(), w_r);
  // R_BV with (cos, sin) of the rounded angles: the first column is v / speed_r, along the flow.
  f.body_from_flow << ca * cb, -ca * sb, -sa,  //
      sb, cb, 0.0,                            //
      sa * cb, -sa * sb, ca;
  return f;
}

GliderAccelerations glider_accelerations(const GliderParams& p, const Eigen::Matrix3d& R, const Eigen::Vector3d& v,
                                         const Eigen::Vector3d& omega, const GliderInput& u) {
  const Eigen::Vector3d m(p.mass[0], p.mass[1], p.mass[2]);
  const Eigen::Vector3d J(p.inertia[0], p.inertia[1], p.inertia[2]);
  const Eigen::Vector3d dJ(p.rate_damping[0], p.rate_damping[1], p.rate_damping[2]);

  const FlowFrame f = regularised_flow(v, p.flow_scale);
  const double a = f.alpha, b = f.beta, d = u.delta;
  const double qs = 0.5 * p.rho * f.speed * f.speed * p.area;
  const Eigen::Matrix3d& rbv = f.body_from_flow;

  // Forces in the flow frame (docs/model/glider.md, "Hydrodynamics"): drag along -x_V, side force
  // along y_V, lift along -z_V
  // (the -L of the later estimators; +L gives a nonsense steady state at alpha ~ 111 deg).
  // F_S uses its formula (one version of the group's code zeroes it).
  const double drag = qs * (p.cd0 + p.cd_alpha * a * a + p.cd_delta * d * d);
  const double side = qs * (p.cfs_beta * b + p.cfs_delta * d);
  double lift = qs * (p.cl0 + p.cl_alpha * a);
  if (p.lift_cos_alpha) lift *= std::cos(a);  // the later code's empirical tweak
  const Eigen::Vector3d force = rbv * Eigen::Vector3d(-drag, side, -lift);

  // Moments ("Hydrodynamics"); the K_q rate damping sits inside q_S, so it scales with V^2.
  const Eigen::Vector3d moment_flow(qs * (p.cmr_beta * b + p.kq[0] * omega.x()),
                                    qs * (p.cm0 + p.cmp_alpha * a + p.kq[1] * omega.y()),
                                    qs * (p.cmy_beta * b + p.kq[2] * omega.z() + p.cmy_delta * d));
  const Eigen::Vector3d torque = rbv * moment_flow;

  const Eigen::Vector3d k_body = R.row(2).transpose();  // R^T k: gravity direction in the body
  const Eigen::Vector3d mv = m.cwiseProduct(v);
  const Eigen::Vector3d jw = J.cwiseProduct(omega);
  const Eigen::Vector3d r_w(0.0, 0.0, p.offset_mass_z);
  const Eigen::Vector3d r_p(u.rp1, 0.0, 0.0);

  // "Equations of motion": M v' = (M v) x w + m0 g R^T k + F_hyd. The movable and offset masses act only
  // through their gravity moments (the decoupled model).
  const Eigen::Vector3d m_vdot = mv.cross(omega) + u.m0 * p.g * k_body + force;
  // J w' = (J w) x w + (M v) x v (Munk moment) + T_hyd + m_w g r_w x R^T k
  //             + m_bar g r_p x R^T k - D_J w.
  const Eigen::Vector3d j_wdot = jw.cross(omega) + mv.cross(v) + torque + p.offset_mass * p.g * r_w.cross(k_body) +
                                 p.movable_mass * p.g * r_p.cross(k_body) - dJ.cwiseProduct(omega);

  return {m_vdot.cwiseQuotient(m), j_wdot.cwiseQuotient(J)};
}

void glider_derivative(const GliderParams& p, const double* x, const GliderInput& u, double* xdot) {
  const GliderState s = unpack_glider_state(x);
  const GliderAccelerations acc = glider_accelerations(p, s.rotation, s.velocity, s.rate, u);
  GliderState d;
  d.position = s.rotation * s.velocity;           // b' = R v
  d.rotation = s.rotation * hat(s.rate);          // R' = R hat(w)
  d.velocity = acc.v_dot;
  d.rate = acc.omega_dot;
  pack_glider_state(d, xdot);
}

GliderState settle_glider(const GliderParams& p, const GliderInput& u, double settle_time) {
  // Fixed-step classical RK4 (dt = 0.01 s, as the reference runs of docs/model/glider.md,
  // "Steady glides"), so the
  // result is deterministic and independent of any tolerance. R is re-orthonormalised after
  // every step.
  constexpr double h = 0.01;
  GliderState s0;
  s0.velocity = Eigen::Vector3d(0.1, 0.0, 0.0);
  using Vec = Eigen::Matrix<double, kGliderStateSize, 1>;
  Vec x, k1, k2, k3, k4, tmp;
  pack_glider_state(s0, x.data());
  const long steps = std::lround(settle_time / h);
  for (long i = 0; i < steps; ++i) {
    glider_derivative(p, x.data(), u, k1.data());
    tmp = x + 0.5 * h * k1;
    glider_derivative(p, tmp.data(), u, k2.data());
    tmp = x + 0.5 * h * k2;
    glider_derivative(p, tmp.data(), u, k3.data());
    tmp = x + h * k3;
    glider_derivative(p, tmp.data(), u, k4.data());
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    GliderState s = unpack_glider_state(x.data());
    s.rotation = orthonormalize(s.rotation);
    pack_glider_state(s, x.data());
  }
  return unpack_glider_state(x.data());
}

}  // namespace obs_track
