// The EKF steps at the estimators' sizes (estimation/kalman.cpp's fixed-size arrays) against the
// Eigen expressions they replace, to the bit (sign of zero included), on random beliefs with the
// structure the estimators give them (diagonal priors, measurement rows with exact zeros and
// ones) and without it, over twelve orders of magnitude of scale.

#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include "obs_track/estimation/kalman.hpp"

using namespace obs_track;

namespace {

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

struct RandomBeliefs {
  std::mt19937_64 rng{20261217};
  std::uniform_real_distribution<double> unit{-1.0, 1.0};

  double scale() { return std::pow(10.0, 6.0 * unit(rng)); }

  // Symmetric positive definite, or diagonal (the estimators' initial covariance).
  Eigen::MatrixXd covariance(int n) {
    const double s = scale();
    if (rng() % 4 == 0) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
      for (int i = 0; i < n; ++i) d(i, i) = s * (0.01 + std::abs(unit(rng)));
      return d;
    }
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = unit(rng);
    Eigen::MatrixXd P = s * (A * A.transpose() + 0.01 * Eigen::MatrixXd::Identity(n, n));
    return 0.5 * (P + P.transpose()).eval();
  }

  // A range row and unit rows for heading and speed (n = 4, m = 3), or random rows.
  Eigen::MatrixXd measurement_rows(int n, int m) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m, n);
    if (rng() % 3 == 0) {
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) H(i, j) = unit(rng);
      return H;
    }
    const double a = unit(rng), b = unit(rng), r = std::hypot(a, b);
    H(0, 0) = a / r;
    H(0, 1) = rng() % 8 == 0 ? 0.0 : b / r;
    for (int i = 1; i < m; ++i) H(i, i + 1) = 1.0;
    return H;
  }

  Eigen::MatrixXd noise(int m) {
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, m);
    for (int i = 0; i < m; ++i) R(i, i) = scale() * (0.01 + std::abs(unit(rng)));
    if (rng() % 4 == 0) R = covariance(m);
    return R;
  }

  Eigen::VectorXd vector(int n) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = rng() % 6 == 0 ? 0.0 : scale() * unit(rng);
    return v;
  }

  Eigen::MatrixXd transition(int n) {
    Eigen::MatrixXd F = Eigen::MatrixXd::Identity(n, n);
    if (rng() % 4 == 0) return F;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (rng() % 2 == 0) F(i, j) += unit(rng);
    return F;
  }
};

void check_update(RandomBeliefs& g, int n, int m, int cases) {
  int differing = 0;
  for (int c = 0; c < cases; ++c) {
    Belief fast{g.vector(n), g.covariance(n)};
    Belief reference = fast;
    const Eigen::MatrixXd H = g.measurement_rows(n, m), R = g.noise(m);
    const Eigen::VectorXd e = g.vector(m);
    joseph_update(fast, e, H, R);
    kalman_reference::joseph_update(reference, e, H, R);
    if (!same_bits(fast.mean, reference.mean) || !same_bits(fast.covariance, reference.covariance)) ++differing;
  }
  CHECK(differing == 0);
}

void check_predict(RandomBeliefs& g, int n, int cases) {
  int differing = 0;
  for (int c = 0; c < cases; ++c) {
    Belief fast{g.vector(n), g.covariance(n)};
    Belief reference = fast;
    const Eigen::MatrixXd F = g.transition(n), Q = g.noise(n);
    predict_covariance(fast, F, Q);
    kalman_reference::predict_covariance(reference, F, Q);
    if (!same_bits(fast.covariance, reference.covariance)) ++differing;
  }
  CHECK(differing == 0);
}

}  // namespace

TEST_CASE("Kalman steps at 4 states and 3 measurements equal Eigen's to the bit", "[ekf][kalman]") {
  RandomBeliefs g;
  check_update(g, 4, 3, 20000);
  check_predict(g, 4, 20000);
}

TEST_CASE("Kalman steps at 2 states and 1 measurement equal Eigen's to the bit", "[ekf][kalman]") {
  RandomBeliefs g;
  check_update(g, 2, 1, 20000);
  check_predict(g, 2, 20000);
}

TEST_CASE("Kalman update: a NaN or an indefinite innovation covariance gets Eigen's answer", "[ekf][kalman]") {
  RandomBeliefs g;
  for (int c = 0; c < 200; ++c) {
    Belief fast{g.vector(4), g.covariance(4)};
    if (c % 2 == 0) fast.covariance(1, 2) = fast.covariance(2, 1) = std::numeric_limits<double>::quiet_NaN();
    Belief reference = fast;
    const Eigen::MatrixXd H = g.measurement_rows(4, 3);
    Eigen::MatrixXd R = g.noise(3);
    if (c % 2 == 1) R(1, 1) = -1e9;  // S not positive definite
    const Eigen::VectorXd e = g.vector(3);
    joseph_update(fast, e, H, R);
    kalman_reference::joseph_update(reference, e, H, R);
    // NaN != NaN: compare the bits.
    CHECK(same_bits(fast.mean, reference.mean));
    CHECK(same_bits(fast.covariance, reference.covariance));
  }
}
