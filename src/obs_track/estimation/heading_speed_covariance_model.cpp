#include "obs_track/estimation/heading_speed_covariance_model.hpp"

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/AutoDiff>

namespace obs_track {

namespace {

template <class S>
using Matrix4 = Eigen::Matrix<S, 4, 4>;

// P' = A P + P A^T + Q_c - P H^T R_c^{-1} H P at the relative state s and depth e (the header),
// with the sine and cosine of the heading s[2] given (rates_with has them already).
template <class S, class Trig>
Matrix4<S> riccati_rate(const Eigen::Matrix<S, 4, 1>& s, const S* e, const Matrix4<S>& P, const Eigen::Matrix4d& Qc,
                        const Eigen::Vector3d& Rc_inv, const Trig& sin_heading, const Trig& cos_heading) {
  using std::sqrt;
  Matrix4<S> A = Matrix4<S>::Zero();
  A(0, 2) = -s[3] * sin_heading;
  A(0, 3) = cos_heading;
  A(1, 2) = s[3] * cos_heading;
  A(1, 3) = sin_heading;
  Eigen::Matrix<S, 3, 4> H = Eigen::Matrix<S, 3, 4>::Zero();
  // The 2D range keeps its own expression: the unicycle's arithmetic stays as it was.
  S r;
  if (e) {
    r = sqrt(s[0] * s[0] + s[1] * s[1] + (*e) * (*e));
  } else {
    r = sqrt(s[0] * s[0] + s[1] * s[1]);
  }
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

template <class S>
Matrix4<S> riccati_rate(const Eigen::Matrix<S, 4, 1>& s, const S* e, const Matrix4<S>& P, const Eigen::Matrix4d& Qc,
                        const Eigen::Vector3d& Rc_inv) {
  using std::cos;
  using std::sin;
  return riccati_rate(s, e, P, Qc, Rc_inv, sin(s[2]), cos(s[2]));
}

// g = -trace(P_pos) and its rates with K = 1 + m AutoDiff directions (drift, then each input).
template <int K>
TraceRates rates_autodiff_with(const HeadingSpeedEkfModel& model, const Eigen::Matrix4d& Qc,
                               const Eigen::Vector3d& Rc_inv, const Feedback& fb, const RelativeMotion& motion) {
  using D = Eigen::Matrix<double, K, 1>;
  using AD = Eigen::AutoDiffScalar<D>;
  const Eigen::Vector4d s(fb.state[0], fb.state[1], fb.state[model.heading_index], fb.state[model.speed_index]);
  const Eigen::Matrix4d P = fb.covariance.topLeftCorner<4, 4>();
  const double depth = motion.position.z();
  const Eigen::Matrix4d P_dot = riccati_rate<double>(s, model.range_3d ? &depth : nullptr, P, Qc, Rc_inv);
  // s' = f0 + g u: f0 = [v_r, 0, 0], g = [0; 0; E] (the input sets the heading and speed rates).
  const Eigen::Vector4d f0(motion.velocity.x(), motion.velocity.y(), 0.0, 0.0);
  Eigen::Matrix<AD, 4, 1> xs;
  for (int i = 0; i < 4; ++i) {
    D d = D::Zero();
    d[0] = f0[i];
    for (int j = 0; j + 1 < K; ++j) d[j + 1] = i >= 2 ? model.input_map(i - 2, j) : 0.0;
    xs[i] = AD(s[i], d);
  }
  AD e;
  if (model.range_3d) {
    D d = D::Zero();
    d[0] = motion.velocity.z();
    if (motion.velocity_gain.size() != 0)
      for (int j = 0; j + 1 < K; ++j) d[j + 1] = motion.velocity_gain(2, j);
    e = AD(depth, d);
  }
  Matrix4<AD> Ps;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      D d = D::Zero();
      d[0] = P_dot(i, j);
      Ps(i, j) = AD(P(i, j), d);
    }
  const Matrix4<AD> Pd = riccati_rate<AD>(xs, model.range_3d ? &e : nullptr, Ps, Qc, Rc_inv);
  const AD phi = Pd(0, 0) + Pd(1, 1);  // trace(P'_pos)

  TraceRates out;
  out.order = 2;
  out.g[0] = -(P(0, 0) + P(1, 1));
  out.g[1] = -phi.value();
  out.drift = -phi.derivatives()[0];
  out.gain = -phi.derivatives().template tail<K - 1>();
  return out;
}

// ---------------------------------------------------------------------------------------------
// The same rates without Eigen's AutoDiff: phi needs only P'(0,0) and P'(1,1), but
// riccati_rate<AD> builds all of P' with K-direction derivatives on every one of its 16 entries.
// These are the operations of the AutoDiff evaluation that reach those two entries, in its order
// and with its zeros (a zero's sign can reach the result): AutoDiffScalar's rules (a b:
// (a' b) + (b' a); a / b: (a' b - b' a) (1 / (b b)); sqrt: x' (0.5 / sqrt x); sin: x' cos x;
// cos: x' (-sin x); a double factor scales value and derivatives), and Eigen's fixed-size 4 x 4
// products, whose entries sum their four terms as a tree, (t0 + t1) + (t2 + t3) (Core/Redux.h,
// unrolled, no packets for a non-double scalar). tests/estimation checks them against
// rates_autodiff to the bit.

template <int K>
struct Dual {
  double v = 0.0;
  double d[K] = {};
};

template <int K>
Dual<K> operator+(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v + b.v;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}

template <int K>
Dual<K> operator-(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v - b.v;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}

template <int K>
Dual<K> operator-(const Dual<K>& a) {
  Dual<K> r;
  r.v = -a.v;
  for (int i = 0; i < K; ++i) r.d[i] = -a.d[i];
  return r;
}

template <int K>
Dual<K> operator*(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v * b.v;
  for (int i = 0; i < K; ++i) r.d[i] = (a.d[i] * b.v) + (b.d[i] * a.v);
  return r;
}

template <int K>
Dual<K> scaled(const Dual<K>& a, double s) {
  Dual<K> r;
  r.v = a.v * s;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] * s;
  return r;
}

template <int K>
Dual<K> operator/(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v / b.v;
  const double f = 1.0 / (b.v * b.v);
  for (int i = 0; i < K; ++i) r.d[i] = ((a.d[i] * b.v) - (b.d[i] * a.v)) * f;
  return r;
}

template <int K>
Dual<K> constant(double v) {
  Dual<K> r;
  r.v = v;
  return r;
}

// sum_l a_l b_l as Eigen's unrolled 4-term product entry.
template <int K>
Dual<K> tree(const Dual<K>* a, const Dual<K>* b) {
  return (a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3]);
}

template <int K>
TraceRates rates_with(const HeadingSpeedEkfModel& model, const Eigen::Matrix4d& Qc, const Eigen::Vector3d& Rc_inv,
                      const Feedback& fb, const RelativeMotion& motion) {
  using D = Dual<K>;
  const Eigen::Vector4d s(fb.state[0], fb.state[1], fb.state[model.heading_index], fb.state[model.speed_index]);
  const Eigen::Matrix4d P = fb.covariance.topLeftCorner<4, 4>();
  const double depth = motion.position.z();
  const double sn = std::sin(s[2]), cs = std::cos(s[2]);  // for P' and for A's rows below
  const Eigen::Matrix4d P_dot = riccati_rate<double>(s, model.range_3d ? &depth : nullptr, P, Qc, Rc_inv, sn, cs);
  const Eigen::Vector4d f0(motion.velocity.x(), motion.velocity.y(), 0.0, 0.0);
  D xs[4];
  for (int i = 0; i < 4; ++i) {
    xs[i].v = s[i];
    xs[i].d[0] = f0[i];
    for (int j = 0; j + 1 < K; ++j) xs[i].d[j + 1] = i >= 2 ? model.input_map(i - 2, j) : 0.0;
  }
  // P (rows and columns 0 and 1 are all phi reads) with P' as the drift direction.
  D Ps[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      Ps[i][j].v = P(i, j);
      Ps[i][j].d[0] = P_dot(i, j);
    }
  // Rows 0 and 1 of A; the rest is zero.
  D sin2, cos2;
  sin2.v = sn;
  cos2.v = cs;
  for (int i = 0; i < K; ++i) {
    sin2.d[i] = xs[2].d[i] * cs;
    cos2.d[i] = xs[2].d[i] * (-sn);
  }
  D A[2][4];
  A[0][2] = -xs[3] * sin2;
  A[0][3] = cos2;
  A[1][2] = xs[3] * cos2;
  A[1][3] = sin2;
  // H: rows 0 (p_r^T / r), 1 and 2 (unit).
  D r2 = xs[0] * xs[0] + xs[1] * xs[1];
  if (model.range_3d) {
    D e;
    e.v = depth;
    e.d[0] = motion.velocity.z();
    if (motion.velocity_gain.size() != 0)
      for (int j = 0; j + 1 < K; ++j) e.d[j + 1] = motion.velocity_gain(2, j);
    r2 = r2 + e * e;
  }
  D r;
  r.v = std::sqrt(r2.v);
  for (int i = 0; i < K; ++i) r.d[i] = r2.d[i] * (0.5 / r.v);
  D H[3][4];
  if (r.v > 0.0) {
    H[0][0] = xs[0] / r;
    H[0][1] = xs[1] / r;
  }
  H[1][2] = constant<K>(1.0);
  H[2][3] = constant<K>(1.0);
  D phi_part[2];
  for (int i = 0; i < 2; ++i) {
    // P'(i,i) = (A P)(i,i) + (P A^T)(i,i) + Qc(i,i) - sum_c (Rc_c PHt(i,c)) PHt(i,c).
    D column[4];
    for (int l = 0; l < 4; ++l) column[l] = Ps[l][i];
    D out = (tree(A[i], column) + tree(Ps[i], A[i])) + constant<K>(Qc(i, i));
    for (int c = 0; c < 3; ++c) {
      const D pht = tree(Ps[i], H[c]);
      out = out - scaled(pht, Rc_inv[c]) * pht;
    }
    phi_part[i] = out;
  }
  const D phi = phi_part[0] + phi_part[1];

  TraceRates out;
  out.order = 2;
  out.g[0] = -(P(0, 0) + P(1, 1));
  out.g[1] = -phi.v;
  out.drift = -phi.d[0];
  out.gain.resize(K - 1);
  for (int j = 0; j + 1 < K; ++j) out.gain[j] = -phi.d[j + 1];
  return out;
}

}  // namespace

HeadingSpeedCovarianceModel::HeadingSpeedCovarianceModel(const HeadingSpeedEkfModel& model, double dt)
    : model_(model) {
  Qc_ = model.Q / dt;
  for (int i = 0; i < 3; ++i) Rc_inv_[i] = 1.0 / (model.R[i] * dt);
  if (model.input_map.rows() != 2 || (model.input_map.cols() != 2 && model.input_map.cols() != 3))
    throw std::invalid_argument("heading-speed covariance model: the input map must be 2 x 2 or 2 x 3");
}

Eigen::Matrix4d HeadingSpeedCovarianceModel::covariance_rate(const Eigen::Vector4d& s, const Eigen::Matrix4d& P,
                                                             double depth) const {
  return riccati_rate<double>(s, model_.range_3d ? &depth : nullptr, P, Qc_, Rc_inv_);
}

TraceRates HeadingSpeedCovarianceModel::rates(const Feedback& fb, const RelativeMotion& motion) const {
  if (model_.input_map.cols() == 2) return rates_with<3>(model_, Qc_, Rc_inv_, fb, motion);
  return rates_with<4>(model_, Qc_, Rc_inv_, fb, motion);
}

TraceRates HeadingSpeedCovarianceModel::rates_autodiff(const Feedback& fb, const RelativeMotion& motion) const {
  if (model_.input_map.cols() == 2) return rates_autodiff_with<3>(model_, Qc_, Rc_inv_, fb, motion);
  return rates_autodiff_with<4>(model_, Qc_, Rc_inv_, fb, motion);
}

}  // namespace obs_track
