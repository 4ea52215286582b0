// The unicycle barrier's Lie derivatives (dB/dt = Lf B + Lg B u, paper Eq. 16-17) and the
// observability matrices against finite differences and known cases.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

// B along the relative dynamics x_r' = v cos psi - v_xta, psi' = u2, v' = u1, v_ta' = a_ta,
// advanced by h from the given state (a straight line in the combined state, which is all a
// central difference of the time derivative needs).
double barrier_after(const Eigen::Vector4d& s, const TargetState& tg, const Eigen::Vector2d& u, double h) {
  const Eigen::Vector4d ds(s[3] * std::cos(s[2]) - tg.velocity.x(), s[3] * std::sin(s[2]) - tg.velocity.y(), u[1], u[0]);
  TargetState moved = tg;
  moved.velocity += h * tg.acceleration;
  return unicycle_barrier(s + h * ds, moved).B;
}

}  // namespace

TEST_CASE("barrier time derivative matches central differences at random states", "[barrier]") {
  test::RandomPoints rng(42);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector4d s(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-4, 4), rng.uniform(-0.3, 0.3));
    TargetState tg;
    tg.position.setZero();
    tg.velocity = Eigen::Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    tg.acceleration = Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01));
    const Eigen::Vector2d u(rng.uniform(-0.3, 0.3), rng.uniform(-0.8, 0.8));

    const BarrierTerms b = unicycle_barrier(s, tg);
    const double h = 1e-5;
    const double numeric = (barrier_after(s, tg, u, h) - barrier_after(s, tg, u, -h)) / (2 * h);
    const double analytic = b.LfB + b.LgB.dot(u);
    const double scale = 1.0 + std::abs(numeric);
    REQUIRE(std::abs(analytic - numeric) <= 1e-6 * scale);

    // The drift part alone is dB/dt at u = 0.
    const double drift = (barrier_after(s, tg, Eigen::Vector2d::Zero(), h) -
                          barrier_after(s, tg, Eigen::Vector2d::Zero(), -h)) / (2 * h);
    REQUIRE(std::abs(b.LfB - drift) <= 1e-6 * (1.0 + std::abs(drift)));
    REQUIRE(b.B == Approx(b.D * b.D));
  }
}

TEST_CASE("straight-line approach has a singular observability matrix", "[barrier]") {
  // Driving straight at a static target: relative velocity parallel to relative position.
  TargetState tg{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const Eigen::Vector4d s(3.0, 1.0, std::atan2(-1.0, -3.0), 0.2);
  const BarrierTerms b = unicycle_barrier(s, tg);
  CHECK(std::abs(b.D) < 1e-15);
  CHECK(inverse_condition_number_2x2(3.0, 1.0, 0.2 * std::cos(s[2]), 0.2 * std::sin(s[2])) < 1e-15);
}

TEST_CASE("inverse condition number against the SVD and known cases", "[observability]") {
  CHECK(inverse_condition_number_2x2(1, 0, 0, 1) == Approx(1.0));
  CHECK(inverse_condition_number_2x2(2, 0, 0, 0.5) == Approx(0.25));
  CHECK(inverse_condition_number_2x2(0, 0, 0, 0) == 0.0);
  CHECK(inverse_condition_number_2x2(1, 2, 2, 4) == Approx(0.0).margin(1e-15));
  test::RandomPoints rng(7);
  for (int i = 0; i < 200; ++i) {
    Eigen::Matrix2d m;
    m << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1), rng.uniform(-1, 1);
    REQUIRE(inverse_condition_number_2x2(m(0, 0), m(0, 1), m(1, 0), m(1, 1)) ==
            Approx(inverse_condition_number(m)).epsilon(1e-10));
  }
}

TEST_CASE("the fixed-size SVD of Eq. 19's matrix gives the dynamic one's score to the bit", "[observability]") {
  // The unicycle's per-sample inv_cond_full uses JacobiSVD<Matrix<double, 6, 4>>; it replaced
  // JacobiSVD<MatrixXd>, and every timeseries must keep its digits.
  test::RandomPoints rng(21);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector4d s(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-4, 4), rng.uniform(-0.3, 0.3));
    const TargetState tg{Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                         Eigen::Vector2d::Zero()};
    const Eigen::Matrix<double, 6, 4> o = unicycle_observability_matrix(s, tg);
    const Eigen::MatrixXd dynamic = o;
    REQUIRE(inverse_condition_number(o) == inverse_condition_number(dynamic));
  }
}

TEST_CASE("full observability matrix (Eq. 19) rows are gradients of the Lie derivatives", "[observability]") {
  test::RandomPoints rng(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector4d s(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 3), rng.uniform(-0.3, 0.3));
    TargetState tg{Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                   Eigen::Vector2d::Zero()};
    // L_f h1 with h1 = range^2 / 2: x_r v_xr + y_r v_yr.
    auto lie1 = [&](const Eigen::Vector4d& z) {
      return z[0] * (z[3] * std::cos(z[2]) - tg.velocity.x()) + z[1] * (z[3] * std::sin(z[2]) - tg.velocity.y());
    };
    const auto o = unicycle_observability_matrix(s, tg);
    for (int j = 0; j < 4; ++j) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e[j] = 1e-6;
      const double fd = (lie1(s + e) - lie1(s - e)) / 2e-6;
      REQUIRE(o(3, j) == Approx(fd).epsilon(1e-6).margin(1e-8));
    }
    REQUIRE(o.row(0).head<2>().transpose() == s.head<2>());
    REQUIRE(o.bottomRows<2>().isZero());
  }
}
