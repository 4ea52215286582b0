#include "obs_track/estimation/kalman.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "obs_track/math/small_ldlt.hpp"

namespace obs_track {

namespace kalman_reference {

void predict_covariance(Belief& b, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q) {
  b.covariance = F * b.covariance * F.transpose() + Q;
  b.covariance = 0.5 * (b.covariance + b.covariance.transpose()).eval();
}

void joseph_update(Belief& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                   const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd& P = b.covariance;
  const Eigen::MatrixXd PHt = P * H.transpose();
  const Eigen::MatrixXd S = H * PHt + R;
  // K = P H^T S^{-1}  <=>  S K^T = H P (S and P symmetric).
  const Eigen::MatrixXd K = S.ldlt().solve(PHt.transpose()).transpose();
  b.mean += K * innovation;
  const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(P.rows(), P.cols()) - K * H;
  b.covariance = IKH * P * IKH.transpose() + K * R * K.transpose();
  b.covariance = 0.5 * (b.covariance + b.covariance.transpose()).eval();
}

}  // namespace kalman_reference

namespace {

// The two EKF steps at the estimators' sizes (4 states and 3 measurements: unicycle and AUV;
// 2 and 1: glider) on plain arrays, with the arithmetic of the Eigen 3.4 code above (SSE2,
// packets of two doubles, no FMA), operation for operation, so that every result is the same
// double; at these sizes Eigen's dynamic-size dispatch and its ten heap temporaries per update
// cost several times the arithmetic. What that code does, and these repeat:
// - a product of dynamic matrices this small is a lazy (coefficient-based) product: each
//   coefficient summed over k in order, from 0 where the destination column is written in
//   packets of two (the pairs of the column-major array's 16-byte-aligned storage that lie
//   within one column) and from the first term where a coefficient is written alone (which can
//   differ in the sign of a zero only);
// - x + A * B (and I - K H) is x assigned, then the product added to (subtracted from) it;
// - K * innovation is a matrix-vector kernel into a zeroed temporary: per row, from 0, in order;
// - the LDLT of S is small_ldlt.hpp's factorisation (Eigen's, checked to the bit there); its
//   solve of S X = (P H^T)^T writes X row-major (the plain type of a transposed matrix), so
//   Eigen's triangular matrix solve runs as the transposed problem from the right: the
//   transpositions, the unit-lower solve (each entry less its terms in order, no zero skipped),
//   the division by D, the unit-upper solve (each entry less its terms in order, from the
//   nearest row below), the transpositions back.
// tests/estimation/test_kalman.cpp compares both steps with the Eigen code to the bit, sign of
// zero included. Anything that is not a finite number, or a pivot of S at or below 0, goes to the
// Eigen code, so the two cannot differ in what they do with a NaN or an indefinite S.

// A column-major R x C array, as Eigen stores a dynamic matrix.
template <int R, int C>
struct Small {
  double v[C][R];
  double& operator()(int i, int j) { return v[j][i]; }
  double operator()(int i, int j) const { return v[j][i]; }
};

template <int R, int C>
bool load(Small<R, C>& out, const Eigen::MatrixXd& m) {
  bool finite = true;
  for (int j = 0; j < C; ++j)
    for (int i = 0; i < R; ++i) {
      out(i, j) = m(i, j);
      finite = finite && std::isfinite(out(i, j));
    }
  return finite;
}

// Whether Eigen writes coefficient (i, j) of a column-major R-row destination in a packet: its
// pair in the aligned storage (linear index with the last bit flipped) is in the same column.
template <int R>
constexpr bool written_in_packet(int i, int j) {
  const int linear = j * R + i, partner = linear ^ 1;
  return partner / R == j;
}

// A * B as Eigen's lazy product (see above), or A * B^T where Transposed.
template <int R, int K, int C, bool Transposed, int BR, int BC>
Small<R, C> product(const Small<R, K>& A, const Small<BR, BC>& B) {
  auto b = [&](int k, int j) { return Transposed ? B(j, k) : B(k, j); };
  Small<R, C> out;
  for (int j = 0; j < C; ++j)
    for (int i = 0; i < R; ++i) {
      double s = A(i, 0) * b(0, j);
      if (written_in_packet<R>(i, j)) s = 0.0 + s;
      for (int k = 1; k < K; ++k) s = s + A(i, k) * b(k, j);
      out(i, j) = s;
    }
  return out;
}

template <int R, int K, int C>
Small<R, C> times(const Small<R, K>& A, const Small<K, C>& B) {
  return product<R, K, C, false>(A, B);
}

template <int R, int K, int C>
Small<R, C> times_transpose(const Small<R, K>& A, const Small<C, K>& B) {
  return product<R, K, C, true>(A, B);
}

// 0.5 * (C + C^T) written back into the belief's matrix.
template <int N>
void store_symmetrised(Eigen::MatrixXd& out, const Small<N, N>& c) {
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) out(i, j) = 0.5 * (c(i, j) + c(j, i));
}

template <int N>
bool predict_small(Belief& b, const Eigen::MatrixXd& F_in, const Eigen::MatrixXd& Q_in) {
  Small<N, N> P, F, Q;
  if (!load(P, b.covariance) || !load(F, F_in) || !load(Q, Q_in)) return false;
  Small<N, N> C = times_transpose<N, N, N>(times<N, N, N>(F, P), F);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) C(i, j) = C(i, j) + Q(i, j);
  store_symmetrised(b.covariance, C);
  return true;
}

template <int N, int M>
bool update_small(Belief& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H_in,
                  const Eigen::MatrixXd& R_in) {
  Small<N, N> P;
  Small<M, N> H;
  Small<M, M> R;
  if (!load(P, b.covariance) || !load(H, H_in) || !load(R, R_in)) return false;
  double e[M];
  for (int i = 0; i < M; ++i) {
    e[i] = innovation[i];
    if (!std::isfinite(e[i])) return false;
  }

  const Small<N, M> PHt = times_transpose<N, N, M>(P, H);
  Small<M, M> S = times<M, N, M>(H, PHt);
  for (int j = 0; j < M; ++j)
    for (int i = 0; i < M; ++i) S(i, j) = S(i, j) + R(i, j);

  SmallLdlt f;
  f.size = M;
  for (int j = 0; j < M; ++j)
    for (int i = j; i < M; ++i) f.a[i][j] = S(i, j);
  if (factorise<M>(f, 0.0) != LdltOutcome::factorised) return false;

  // X = S^{-1} PHt^T (M x N), then K = X^T.
  Small<M, N> X;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < M; ++i) X(i, j) = PHt(j, i);
  for (int k = 0; k < M; ++k)
    if (f.transpositions[k] != k)
      for (int j = 0; j < N; ++j) std::swap(X(k, j), X(f.transpositions[k], j));
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < N; ++j) {
      const double x = X(i, j);
      for (int r = i + 1; r < M; ++r) X(r, j) = X(r, j) - x * f.a[r][i];
    }
  for (int i = 0; i < M; ++i) {
    const double d = f.a[i][i];
    for (int j = 0; j < N; ++j) X(i, j) = std::abs(d) > std::numeric_limits<double>::min() ? X(i, j) / d : 0.0;
  }
  for (int i = M - 2; i >= 0; --i)
    for (int j = 0; j < N; ++j)
      for (int r = i + 1; r < M; ++r) X(i, j) = X(i, j) - X(r, j) * f.a[r][i];
  for (int k = M - 1; k >= 0; --k)
    if (f.transpositions[k] != k)
      for (int j = 0; j < N; ++j) std::swap(X(k, j), X(f.transpositions[k], j));
  Small<N, M> K;
  for (int j = 0; j < M; ++j)
    for (int i = 0; i < N; ++i) K(i, j) = X(j, i);

  for (int i = 0; i < N; ++i) {
    double s = 0.0;
    for (int j = 0; j < M; ++j) s = s + K(i, j) * e[j];
    b.mean[i] = b.mean[i] + (s * 1.0 + 0.0);
  }

  const Small<N, N> KH = times<N, M, N>(K, H);
  Small<N, N> IKH;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) IKH(i, j) = (i == j ? 1.0 : 0.0) - KH(i, j);
  Small<N, N> C = times_transpose<N, N, N>(times<N, N, N>(IKH, P), IKH);
  const Small<N, N> KRKt = times_transpose<N, M, N>(times<N, M, M>(K, R), K);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) C(i, j) = C(i, j) + KRKt(i, j);
  store_symmetrised(b.covariance, C);
  return true;
}

bool square(const Eigen::MatrixXd& m, Eigen::Index n) { return m.rows() == n && m.cols() == n; }

}  // namespace

void predict_covariance(Belief& b, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = b.covariance.rows();
  const bool sized = square(b.covariance, n) && square(F, n) && square(Q, n);
  if (sized && n == 4 && predict_small<4>(b, F, Q)) return;
  if (sized && n == 2 && predict_small<2>(b, F, Q)) return;
  kalman_reference::predict_covariance(b, F, Q);
}

void joseph_update(Belief& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                   const Eigen::MatrixXd& R) {
  const Eigen::Index n = b.covariance.rows(), m = H.rows();
  const bool sized = square(b.covariance, n) && b.mean.size() == n && H.cols() == n && square(R, m) &&
                     innovation.size() == m;
  if (sized && n == 4 && m == 3 && update_small<4, 3>(b, innovation, H, R)) return;
  if (sized && n == 2 && m == 1 && update_small<2, 1>(b, innovation, H, R)) return;
  kalman_reference::joseph_update(b, innovation, H, R);
}

UpdateReport measurement_update(Belief& b, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& H,
                                const Eigen::MatrixXd& R, const RangeUpdate& range) {
  UpdateReport report;
  bool use_range = range.fresh;
  double range_scale = 1.0;
  if (use_range && (range.gate > 0.0 || range.huber > 0.0)) {
    const double s = H.row(0).dot(b.covariance * H.row(0).transpose()) + R(0, 0);
    const double z2 = innovation[0] * innovation[0] / s;
    if (range.gate > 0.0 && z2 > range.gate) {
      use_range = false;
      report.rejected = true;
    } else if (range.huber > 0.0 && std::sqrt(z2) > range.huber) {
      range_scale = std::sqrt(z2) / range.huber;
    }
  }
  const Eigen::Index first = use_range ? 0 : 1;
  const Eigen::Index rows = innovation.size() - first;
  if (rows <= 0) return report;
  if (first == 0 && range_scale == 1.0) {
    const Eigen::MatrixXd S = H * b.covariance * H.transpose() + R;
    report.nis = innovation.dot(S.ldlt().solve(innovation));
    report.dof = static_cast<int>(rows);
    joseph_update(b, innovation, H, R);
    return report;
  }
  const Eigen::VectorXd nu = innovation.tail(rows);
  const Eigen::MatrixXd Hs = H.bottomRows(rows);
  Eigen::MatrixXd Rs = R.bottomRightCorner(rows, rows);
  if (first == 0) Rs(0, 0) *= range_scale;
  const Eigen::MatrixXd S = Hs * b.covariance * Hs.transpose() + Rs;
  report.nis = nu.dot(S.ldlt().solve(nu));
  report.dof = static_cast<int>(rows);
  joseph_update(b, nu, Hs, Rs);
  return report;
}

}  // namespace obs_track
