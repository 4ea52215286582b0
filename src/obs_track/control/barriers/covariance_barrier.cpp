#include "obs_track/control/barriers/covariance_barrier.hpp"

#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "obs_track/control/barriers/glider_relative_motion.hpp"

namespace obs_track {

namespace {

template <class S>
using Matrix4 = Eigen::Matrix<S, 4, 4>;

// P' = A P + P A^T + Q_c - P H^T R_c^{-1} H P at the relative state s (see the header).
template <class S>
Matrix4<S> riccati_rate(const Eigen::Matrix<S, 4, 1>& s, const Matrix4<S>& P, const Eigen::Matrix4d& Qc,
                        const Eigen::Vector3d& Rc_inv) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  Matrix4<S> A = Matrix4<S>::Zero();
  A(0, 2) = -s[3] * sin(s[2]);
  A(0, 3) = cos(s[2]);
  A(1, 2) = s[3] * cos(s[2]);
  A(1, 3) = sin(s[2]);
  Eigen::Matrix<S, 3, 4> H = Eigen::Matrix<S, 3, 4>::Zero();
  const S r = sqrt(s[0] * s[0] + s[1] * s[1]);
  if (r > 0.0) {
    H(0, 0) = s[0] / r;
    H(0, 1) = s[1] / r;
  }
  H(1, 2) = S(1.0);
  H(2, 3) = S(1.0);
  const Eigen::Matrix<S, 4, 3> PHt = P * H.transpose();
  Matrix4<S> out = A * P + P * A.transpose() + Qc.cast<S>();
  for (int i = 0; i < 3; ++i) out -= PHt.col(i) * (Rc_inv[i] * PHt.col(i).transpose());
  return out;
}

}  // namespace

UnicycleCovarianceBarrier::UnicycleCovarianceBarrier(const EkfParams& ekf, double dt, double trace_max, double rate,
                                                     BarrierSoftness softness)
    : Barrier(softness), trace_max_(trace_max), rate_(rate) {
  Qc_.setZero();
  for (int i = 0; i < 4; ++i) Qc_(i, i) = ekf.process_std[static_cast<std::size_t>(i)] *
                                         ekf.process_std[static_cast<std::size_t>(i)] / dt;
  for (int i = 0; i < 3; ++i) {
    const double r = ekf.measurement_std[static_cast<std::size_t>(i)];
    Rc_inv_[i] = 1.0 / (r * r * dt);
  }
}

Eigen::Matrix4d UnicycleCovarianceBarrier::covariance_rate(const Eigen::Vector4d& s, const Eigen::Matrix4d& P) const {
  return riccati_rate<double>(s, P, Qc_, Rc_inv_);
}

CovarianceRates UnicycleCovarianceBarrier::rates(const Eigen::Vector4d& s, const Eigen::Matrix4d& P,
                                                 const TargetState& target) const {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;  // directions: drift, u1, u2
  const Eigen::Matrix4d P_dot = covariance_rate(s, P);
  // x' = f0 + g u: f0 = [v_r, 0, 0], g = [e_v, e_psi] (u1 drives v, u2 drives psi).
  Eigen::Vector4d f0;
  f0 << s[3] * std::cos(s[2]) - target.velocity.x(), s[3] * std::sin(s[2]) - target.velocity.y(), 0.0, 0.0;
  Eigen::Matrix<AD, 4, 1> xs;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d d(f0[i], i == 3 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
    xs[i] = AD(s[i], d);
  }
  Matrix4<AD> Ps;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Ps(i, j) = AD(P(i, j), Eigen::Vector3d(P_dot(i, j), 0.0, 0.0));
  const Matrix4<AD> Pd = riccati_rate<AD>(xs, Ps, Qc_, Rc_inv_);
  const AD phi = Pd(0, 0) + Pd(1, 1);  // trace(P'_pos)

  CovarianceRates out;
  out.h = trace_max_ - (P(0, 0) + P(1, 1));
  out.h_dot = -phi.value();
  out.h_ddot_drift = -phi.derivatives()[0];
  out.h_ddot_gain = -phi.derivatives().tail<2>();
  return out;
}

BarrierCondition UnicycleCovarianceBarrier::condition(const Feedback& fb) const {
  const Eigen::Matrix4d P = fb.covariance.topLeftCorner<4, 4>();
  const CovarianceRates r = rates(fb.state.head<4>(), P, fb.target);
  BarrierCondition c;
  c.value = r.h;
  c.drift = r.h_ddot_drift + 2.0 * rate_ * r.h_dot + rate_ * rate_ * r.h;
  c.gain = r.h_ddot_gain;
  return c;
}

GliderCovarianceBarrier::GliderCovarianceBarrier(const GliderParams& model, const GliderEkfParams& ekf, double dt,
                                                 double trace_max, double rate, BarrierSoftness softness)
    : Barrier(softness),
      model_(model),
      qc_(ekf.process_std * ekf.process_std / dt),
      rho_(1.0 / (ekf.range_std * ekf.range_std * dt)),
      trace_max_(trace_max),
      rate_(rate) {}

Eigen::Matrix2d GliderCovarianceBarrier::covariance_rate(const Eigen::Vector3d& position,
                                                         const Eigen::Matrix2d& P) const {
  const Eigen::Vector2d w = P * position.head<2>();
  const double M = position.squaredNorm();
  Eigen::Matrix2d out = qc_ * Eigen::Matrix2d::Identity();
  if (M > 0.0) out -= rho_ * w * w.transpose() / M;
  return out;
}

GliderCovarianceRates GliderCovarianceBarrier::rates(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                                     const Eigen::Matrix2d& P) const {
  GliderCovarianceRates out;
  out.h = trace_max_ - P.trace();
  const Eigen::Vector2d p = position.head<2>(), v = velocity.head<2>();
  const double e = position.z(), ve = velocity.z();
  const double M = position.squaredNorm();
  if (M <= 0.0) {
    out.h_dot = -2.0 * qc_;
    return out;
  }
  // w = P p, M = r^2, N = ||w||^2 and P with their rates; the second rates without the input's
  // part (the terms in a_r, collected in the weight below).
  const Eigen::Vector2d w = P * p;
  const double N = w.squaredNorm();
  const Eigen::Matrix2d P1 = covariance_rate(position, P);
  const Eigen::Vector2d w1 = P1 * p + P * v;
  const double M1 = 2.0 * p.dot(v) + 2.0 * e * ve;
  const double N1 = 2.0 * w.dot(w1);
  const Eigen::Matrix2d P2 =
      -rho_ * (w1 * w.transpose() + w * w1.transpose()) / M + rho_ * (M1 / (M * M)) * w * w.transpose();
  const Eigen::Vector2d w2 = P2 * p + 2.0 * P1 * v;              // + P a
  const double M2 = 2.0 * v.squaredNorm() + 2.0 * ve * ve;       // + 2 p . a + 2 e a_e
  const double N2 = 2.0 * w1.squaredNorm() + 2.0 * w.dot(w2);    // + 2 w . P a
  const double s1 = N1 / M - N * M1 / (M * M);
  const double s2 = N2 / M - 2.0 * N1 * M1 / (M * M) - N * M2 / (M * M) + 2.0 * N * M1 * M1 / (M * M * M);
  out.h_dot = -2.0 * qc_ + rho_ * N / M;
  out.h_ddot = rho_ * s1;
  out.h_dddot_drift = rho_ * s2;
  const Eigen::Vector2d g = 2.0 * (P * w) / M - (2.0 * N / (M * M)) * p;
  out.h_dddot_weight = rho_ * Eigen::Vector3d(g.x(), g.y(), -2.0 * N * e / (M * M));
  return out;
}

BarrierCondition GliderCovarianceBarrier::condition(const Feedback& fb) const {
  const GliderRelativeMotion m = glider_relative_motion(model_, fb);
  const Eigen::Matrix2d P = fb.covariance.topLeftCorner<2, 2>();
  const GliderCovarianceRates r = rates(m.position, m.velocity, P);
  const double l = rate_;
  const double drift = r.h_dddot_drift + 3.0 * l * r.h_ddot + 3.0 * l * l * r.h_dot + l * l * l * r.h;
  return glider_condition(m, r.h, drift, r.h_dddot_weight);
}

}  // namespace obs_track
