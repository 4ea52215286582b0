// The exact CBF-QP solver against brute force on random problems, infeasible ones included.

#include <catch2/catch.hpp>

#include "obs_track/math/halfspace_box_qp.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

double cost(const HalfspaceBoxQp& p, const Eigen::VectorXd& u) {
  return (u - p.nominal).cwiseAbs2().dot(p.weights);
}

HalfspaceBoxQp random_problem(test::RandomPoints& rng, double weight_spread) {
  HalfspaceBoxQp p;
  p.lower = Eigen::Vector2d(rng.uniform(-1, 0), rng.uniform(-1, 0));
  p.upper = p.lower + Eigen::Vector2d(rng.uniform(0.1, 2), rng.uniform(0.1, 2));
  p.nominal = Eigen::Vector2d(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
  p.weights = Eigen::Vector2d(1.0, rng.uniform(1.0 / weight_spread, weight_spread));
  p.a = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1));
  p.b = rng.uniform(-1.5, 1.5);
  return p;
}

}  // namespace

TEST_CASE("halfspace-box QP matches a dense brute-force search", "[qp]") {
  test::RandomPoints rng(11);
  int seen_inactive = 0, seen_active = 0, seen_infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const HalfspaceBoxQp p = random_problem(rng, trial % 2 ? 40.0 : 1.0);
    const HalfspaceBoxQpSolution s = solve(p);
    REQUIRE((s.u.array() >= p.lower.array() - 1e-15).all());
    REQUIRE((s.u.array() <= p.upper.array() + 1e-15).all());

    // Brute force: best feasible grid point, and the largest a.u over the box.
    const int n = 600;
    double best = std::numeric_limits<double>::infinity(), max_au = -best;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector2d u = p.lower + (p.upper - p.lower).cwiseProduct(Eigen::Vector2d(i, j) / n);
        max_au = std::max(max_au, p.a.dot(u));
        if (p.a.dot(u) >= p.b) best = std::min(best, cost(p, u));
      }
    }
    if (s.status == QpStatus::infeasible) {
      ++seen_infeasible;
      REQUIRE(max_au < p.b);                              // the grid finds no feasible point either
      REQUIRE(p.a.dot(s.u) >= max_au - 1e-12);            // and u maximises a.u over the box
      REQUIRE(s.residual < 0.0);
    } else {
      s.status == QpStatus::active ? ++seen_active : ++seen_inactive;
      REQUIRE(s.residual >= -1e-12);
      if (s.status == QpStatus::active) {
        // KKT: u = clip(u_nom + lambda a / w), lambda >= 0, constraint tight.
        const Eigen::VectorXd kkt =
            (p.nominal + s.multiplier * p.a.cwiseQuotient(p.weights)).cwiseMax(p.lower).cwiseMin(p.upper);
        REQUIRE(s.multiplier >= 0.0);
        REQUIRE((kkt - s.u).norm() <= 1e-12);
        REQUIRE(std::abs(s.residual) <= 1e-12);
      }
      // The grid is a feasible subset: the exact optimum is no worse than the best grid point, and
      // not much better (grid spacing bounds the gap).
      if (std::isfinite(best)) {
        REQUIRE(cost(p, s.u) <= best + 1e-12);
        REQUIRE(cost(p, s.u) >= best - 0.05 * (1.0 + best));
      }
    }
  }
  CHECK(seen_inactive > 20);
  CHECK(seen_active > 20);
  CHECK(seen_infeasible > 5);
}

TEST_CASE("halfspace-box QP: hand-derived cases", "[qp]") {
  HalfspaceBoxQp p;
  p.nominal = Eigen::Vector2d(0, 0);
  p.weights = Eigen::Vector2d(1, 1);
  p.lower = Eigen::Vector2d(-1, -1);
  p.upper = Eigen::Vector2d(1, 1);
  p.a = Eigen::Vector2d(1, 1);

  SECTION("inactive: the nominal is feasible") {
    p.b = -0.5;
    const auto s = solve(p);
    CHECK(s.status == QpStatus::inactive);
    CHECK(s.u.isZero());
  }
  SECTION("active: projection onto u1 + u2 = 1 is (0.5, 0.5)") {
    p.b = 1.0;
    const auto s = solve(p);
    CHECK(s.status == QpStatus::active);
    CHECK(s.u[0] == Approx(0.5));
    CHECK(s.u[1] == Approx(0.5));
    CHECK(s.multiplier == Approx(0.5));
  }
  SECTION("active with a bound hit: u1 + 3 u2 = 3.5 needs u2 = 1, then u1 = 0.5") {
    p.a = Eigen::Vector2d(1, 3);
    p.b = 3.5;
    const auto s = solve(p);
    CHECK(s.status == QpStatus::active);
    CHECK(s.u[1] == Approx(1.0));
    CHECK(s.u[0] == Approx(0.5));
  }
  SECTION("infeasible: the corner maximising a.u") {
    p.b = 2.5;
    const auto s = solve(p);
    CHECK(s.status == QpStatus::infeasible);
    CHECK(s.u == Eigen::Vector2d(1, 1));
    CHECK(s.residual == Approx(-0.5));
  }
  SECTION("a = 0 with b > 0 is infeasible and keeps the nominal") {
    p.a.setZero();
    p.b = 0.1;
    const auto s = solve(p);
    CHECK(s.status == QpStatus::infeasible);
    CHECK(s.u.isZero());
  }
}
