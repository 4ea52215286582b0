// The exact active-set QP of the multi-barrier filter (math/small_qp.hpp) against the
// one-halfspace breakpoint solver and against brute force over a fine grid.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "obs_track/math/halfspace_box_qp.hpp"
#include "obs_track/math/small_qp.hpp"
#include "obs_track/math/small_qp_screen.hpp"
#include "reference_small_qp.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

// Box rows lo <= z_i <= hi for the first two variables, appended to G z >= h.
void add_box(SmallQp& qp, double lo0, double hi0, double lo1, double hi1) {
  const Eigen::Index m = qp.G.rows(), n = qp.G.cols();
  qp.G.conservativeResize(m + 4, n);
  qp.h.conservativeResize(m + 4);
  qp.G.bottomRows(4).setZero();
  qp.G(m, 0) = 1;
  qp.h[m] = lo0;
  qp.G(m + 1, 0) = -1;
  qp.h[m + 1] = -hi0;
  qp.G(m + 2, 1) = 1;
  qp.h[m + 2] = lo1;
  qp.G(m + 3, 1) = -1;
  qp.h[m + 3] = -hi1;
}

double cost(const SmallQp& qp, const Eigen::VectorXd& z) {
  return qp.weights.dot((z - qp.target).cwiseAbs2());
}

// The solver under test on the former solver's problem.
SmallQp as_small_qp(const reference::ReferenceQp& ref) {
  SmallQp qp;
  qp.weights = ref.weights;
  qp.target = ref.target;
  qp.G = ref.G;
  qp.h = ref.h;
  return qp;
}

// The solver's z, multipliers and active set (of m rows) equal the former solver's to the bit.
void require_same_solution(const SmallQpSolution& got, const reference::ReferenceSolution& want, int m) {
  REQUIRE(got.z.size() == want.z.size());
  for (Eigen::Index i = 0; i < want.z.size(); ++i) REQUIRE(got.z[i] == want.z[i]);
  REQUIRE(got.multipliers.size() == want.multipliers.size());
  for (Eigen::Index j = 0; j < want.multipliers.size(); ++j) REQUIRE(got.multipliers[j] == want.multipliers[j]);
  for (int j = 0; j < m; ++j) REQUIRE(got.active[static_cast<std::size_t>(j)] == want.active[static_cast<std::size_t>(j)]);
}

}  // namespace

TEST_CASE("small QP: no constraint active returns the target", "[small_qp]") {
  SmallQp qp;
  qp.weights = Eigen::Vector2d(1, 2);
  qp.target = Eigen::Vector2d(0.1, -0.2);
  qp.G = Eigen::MatrixXd(0, 2);
  qp.h = Eigen::VectorXd(0);
  add_box(qp, -1, 1, -1, 1);
  const SmallQpSolution s = solve(qp);
  REQUIRE(s.feasible);
  CHECK(s.z.isApprox(qp.target));
  CHECK(s.active_sets_tried == 1);
}

TEST_CASE("small QP: one halfspace and a box agrees with the breakpoint solver", "[small_qp]") {
  test::RandomPoints rng(11);
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    HalfspaceBoxQp ref;
    ref.nominal = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1));
    ref.weights = Eigen::Vector2d(rng.uniform(0.2, 3), rng.uniform(0.2, 3));
    ref.a = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1));
    ref.b = rng.uniform(-1, 1);
    ref.lower = Eigen::Vector2d(-0.5, -0.8);
    ref.upper = Eigen::Vector2d(0.5, 0.8);
    const HalfspaceBoxQpSolution r = solve(ref);

    SmallQp qp;
    qp.weights = ref.weights;
    qp.target = ref.nominal;
    qp.G = ref.a.transpose();
    qp.h = Eigen::VectorXd::Constant(1, ref.b);
    add_box(qp, -0.5, 0.5, -0.8, 0.8);
    const SmallQpSolution s = solve(qp);
    INFO("trial " << trial);
    REQUIRE(s.feasible == (r.status != QpStatus::infeasible));
    if (!s.feasible) continue;
    REQUIRE((s.z - r.u).norm() <= 1e-9);
    ++compared;
  }
  CHECK(compared > 1000);
}

TEST_CASE("small QP: several halfspaces and soft slacks against brute force on a grid", "[small_qp]") {
  test::RandomPoints rng(5);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int hard = 1 + trial % 3;
    const int soft = trial % 2;
    const int rows = hard + soft;
    SmallQp qp;
    qp.weights = Eigen::VectorXd::Ones(2 + soft);
    qp.target = Eigen::VectorXd::Zero(2 + soft);
    qp.target.head<2>() = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1));
    qp.G = Eigen::MatrixXd::Zero(rows, 2 + soft);
    qp.h = Eigen::VectorXd::Zero(rows);
    for (int j = 0; j < rows; ++j) {
      qp.G(j, 0) = rng.uniform(-1, 1);
      qp.G(j, 1) = rng.uniform(-1, 1);
      qp.h[j] = rng.uniform(-0.6, 0.4);
    }
    const double penalty = 5.0;
    if (soft) {
      qp.G(rows - 1, 2) = 1.0;
      qp.weights[2] = penalty;
    }
    add_box(qp, -1, 1, -1, 1);
    const SmallQpSolution s = solve(qp);

    // Brute force over u on a grid; a soft row's best slack is max(0, h - g . u).
    const int N = 400;
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d best_u;
    for (int i = 0; i <= N; ++i) {
      for (int k = 0; k <= N; ++k) {
        const Eigen::Vector2d u(-1 + 2.0 * i / N, -1 + 2.0 * k / N);
        bool ok = true;
        double c = (u - qp.target.head<2>()).squaredNorm();
        for (int j = 0; j < hard; ++j) ok = ok && qp.G.row(j).head<2>().dot(u) >= qp.h[j];
        if (!ok) continue;
        if (soft) {
          const double sl = std::max(0.0, qp.h[rows - 1] - qp.G.row(rows - 1).head<2>().dot(u));
          c += penalty * sl * sl;
        }
        if (c < best) {
          best = c;
          best_u = u;
        }
      }
    }
    INFO("trial " << trial);
    if (!s.feasible) {
      // The grid may miss a sliver of a feasible set, never find points in an empty one.
      REQUIRE(!std::isfinite(best));
      ++infeasible;
      continue;
    }
    ++feasible;
    for (Eigen::Index j = 0; j < qp.G.rows(); ++j) REQUIRE(qp.G.row(j).dot(s.z) >= qp.h[j] - 1e-9);
    if (soft) REQUIRE(s.z[2] >= -1e-12);
    // Exact optimum: no grid point is better, and the best grid point is close to it.
    if (std::isfinite(best)) {
      REQUIRE(cost(qp, s.z) <= best + 1e-12);
      REQUIRE(best - cost(qp, s.z) <= 0.1);
    }
  }
  CHECK(feasible > 50);
  CHECK(infeasible > 5);
}

TEST_CASE("small QP: a relaxed barrier far out of reach at a high penalty is still solved", "[small_qp]") {
  // The multi-barrier filter's fully relaxed fallback at t = 0.4 s of the unicycle study's
  // covariance + min_range case (seed 1): the covariance row needs +1.0 from a gain of 2.5e-6,
  // scaled to unit gain that is a slack of 4e5 at penalty 1e6, so the multipliers reach 1e12 and
  // z is a small difference of large terms. Before iterative refinement every active set failed
  // the KKT check by rounding and the QP was reported infeasible.
  const double d0 = -1.0064611596018822, d1 = 6.1944339473051686;
  const Eigen::Vector2d g0(2.4969926877959338e-06, -1.0050695371845023e-08), g1(6.3106496173584317, 0.02731869378220772);
  SmallQp qp;
  qp.weights = Eigen::Vector4d(1.0, 1.0, 1e6, 1e6);
  qp.target = Eigen::Vector4d(-0.3, -0.78539816339744828, 0.0, 0.0);
  qp.G = Eigen::MatrixXd::Zero(6, 4);
  qp.h = Eigen::VectorXd::Zero(6);
  qp.G.row(0) << g0.transpose() / g0.norm(), 1.0, 0.0;
  qp.h[0] = -d0 / g0.norm();
  qp.G.row(1) << g1.transpose() / g1.norm(), 0.0, 1.0;
  qp.h[1] = -d1 / g1.norm();
  const double hi[2] = {0.3, 0.78539816339744828};
  for (int i = 0; i < 2; ++i) {
    qp.G(2 + 2 * i, i) = 1.0;
    qp.h[2 + 2 * i] = -hi[i];
    qp.G(3 + 2 * i, i) = -1.0;
    qp.h[3 + 2 * i] = -hi[i];
  }
  const SmallQpSolution s = solve(qp);
  REQUIRE(s.feasible);
  // The input that does most for the unreachable row: u1 at its upper bound; u2 at its lower
  // bound (g0's second component is negative), both to rounding.
  CHECK(s.z[0] == Approx(0.3).margin(1e-12));
  CHECK(s.z[1] == Approx(-0.78539816339744828).margin(1e-12));
  CHECK(s.z[3] == Approx(0.0).margin(1e-9));  // the min_range row holds without its slack
}

TEST_CASE("small QP: the fixed-size solver matches the former dynamic-size one to the bit", "[small_qp]") {
  // Random problems of every size the filters build (2 or 3 inputs, up to 4 barrier rows, hard
  // or soft, with penalties up to the fallback's 1e6, feasible and infeasible, box rows last):
  // the allocation-free solver must give the same z, multipliers, active set and effort as the
  // solver it replaced (tests/support/reference_small_qp.hpp), or the filters' outputs would move.
  test::RandomPoints rng(2026);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int nu = 2 + trial % 2;
    const int barriers = 1 + (trial / 2) % 4;
    int soft = 0;
    std::vector<bool> is_soft(static_cast<std::size_t>(barriers));
    for (int j = 0; j < barriers; ++j) soft += (is_soft[static_cast<std::size_t>(j)] = rng.uniform(0, 1) < 0.4) ? 1 : 0;
    const int n = nu + soft, m = barriers + 2 * nu;
    reference::ReferenceQp ref;
    ref.weights = Eigen::VectorXd::Ones(n);
    ref.target = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < nu; ++i) ref.target[i] = rng.uniform(-1.5, 1.5);
    ref.G = Eigen::MatrixXd::Zero(m, n);
    ref.h = Eigen::VectorXd::Zero(m);
    int slack = nu;
    for (int j = 0; j < barriers; ++j) {
      const double scale = std::pow(10.0, rng.uniform(-3, 3));
      for (int i = 0; i < nu; ++i) ref.G(j, i) = scale * rng.uniform(-1, 1);
      ref.h[j] = scale * rng.uniform(-1, 1.5);
      if (is_soft[static_cast<std::size_t>(j)]) {
        ref.G(j, slack) = 1.0;
        ref.weights[slack] = std::pow(10.0, rng.uniform(0, 6));
        ++slack;
      }
    }
    for (int i = 0; i < nu; ++i) {
      ref.G(barriers + 2 * i, i) = 1.0;
      ref.h[barriers + 2 * i] = -rng.uniform(0.1, 1);
      ref.G(barriers + 2 * i + 1, i) = -1.0;
      ref.h[barriers + 2 * i + 1] = -rng.uniform(0.1, 1);
    }
    const SmallQp qp = as_small_qp(ref);
    const reference::ReferenceSolution want = reference::solve(ref);
    const SmallQpSolution got = solve(qp);
    INFO("trial " << trial);
    REQUIRE(got.feasible == want.feasible);
    REQUIRE(got.active_sets_tried == want.active_sets_tried);
    (want.feasible ? feasible : infeasible) += 1;
    require_same_solution(got, want, m);
  }
  CHECK(feasible > 500);
  CHECK(infeasible > 200);
}

TEST_CASE("small QP: the screen agrees with the enumeration, near-degenerate problems included",
          "[small_qp]") {
  // The screen (math/small_qp_screen.hpp) must only ever say "infeasible" where the
  // enumeration it skips would, and the sets it skips (never-active rows, both bounds of one
  // input) must be sets the enumeration would reject: problems built on the edge, rows whose
  // best value over the box misses or meets zero by 10^-15 to 10^0 of their size, alone or as
  // a pair crossing near a corner, 2 or 3 inputs, hard and soft rows, the fallback's penalties.
  // Each is solved with the screen and by the former solver (which has none), and must match
  // to the bit.
  test::RandomPoints rng(77);
  int certified = 0, infeasible = 0, feasible = 0, screened_rows = 0, must_rows = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    const int nu = 2 + trial % 2;
    const int barriers = 1 + (trial / 2) % 4;
    int soft = 0;
    std::vector<bool> is_soft(static_cast<std::size_t>(barriers));
    for (int j = 0; j < barriers; ++j) soft += (is_soft[static_cast<std::size_t>(j)] = rng.uniform(0, 1) < 0.3) ? 1 : 0;
    const int n = nu + soft, m = barriers + 2 * nu;
    reference::ReferenceQp ref;
    ref.weights = Eigen::VectorXd::Ones(n);
    for (int i = 0; i < nu; ++i) ref.weights[i] = trial % 3 == 0 ? 1.0 : std::pow(10.0, rng.uniform(-1, 1));
    ref.target = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < nu; ++i) ref.target[i] = rng.uniform(-1.5, 1.5);
    ref.G = Eigen::MatrixXd::Zero(m, n);
    ref.h = Eigen::VectorXd::Zero(m);
    Eigen::VectorXd lo(nu), hi(nu);
    for (int i = 0; i < nu; ++i) {
      lo[i] = -rng.uniform(0.1, 1);
      hi[i] = rng.uniform(0.1, 1);
    }
    int slack = nu;
    for (int j = 0; j < barriers; ++j) {
      const double scale = std::pow(10.0, rng.uniform(-3, 3));
      for (int i = 0; i < nu; ++i) ref.G(j, i) = scale * rng.uniform(-1, 1);
      if (rng.uniform(0, 1) < 0.2) ref.G(j, static_cast<int>(rng.uniform(0, nu - 1e-9))) = 0.0;  // parallel to a face
      // The row's best value over the box, then h just above or below it.
      double best = 0.0, size = 0.0;
      for (int i = 0; i < nu; ++i) {
        best += std::max(ref.G(j, i) * lo[i], ref.G(j, i) * hi[i]);
        size += std::abs(ref.G(j, i));
      }
      const double miss = (rng.uniform(0, 1) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, rng.uniform(-15, 0)) * size;
      ref.h[j] = rng.uniform(0, 1) < 0.7 ? best + miss : scale * rng.uniform(-1, 1.5);
      if (j == 1 && rng.uniform(0, 1) < 0.5) {
        // A pair that meets only near a corner: the second row the negation of the first,
        // shifted by the miss.
        ref.G.row(j).head(nu) = -ref.G.row(0).head(nu) * rng.uniform(0.1, 10);
        ref.h[j] = -ref.h[0] * (ref.G(j, 0) / (ref.G(0, 0) != 0.0 ? -ref.G(0, 0) : 1.0)) + miss;
      }
      if (is_soft[static_cast<std::size_t>(j)]) {
        ref.G(j, slack) = 1.0;
        ref.weights[slack] = std::pow(10.0, rng.uniform(0, 6));
        ++slack;
      }
    }
    for (int i = 0; i < nu; ++i) {
      ref.G(barriers + 2 * i, i) = 1.0;
      ref.h[barriers + 2 * i] = lo[i];
      ref.G(barriers + 2 * i + 1, i) = -1.0;
      ref.h[barriers + 2 * i + 1] = -hi[i];
    }
    const SmallQp qp = as_small_qp(ref);
    const SmallQpScreen sieve = screen(qp);
    const bool says_infeasible = sieve.infeasible;
    for (int j = 0; j < m; ++j) screened_rows += sieve.never_active[static_cast<std::size_t>(j)] ? 1 : 0;
    for (int j = 0; j < m; ++j) must_rows += sieve.must_be_active[static_cast<std::size_t>(j)] && !sieve.infeasible ? 1 : 0;
    const reference::ReferenceSolution want = reference::solve(ref);
    const SmallQpSolution got = solve(qp);
    INFO("trial " << trial);
    if (says_infeasible) REQUIRE(!want.feasible);
    certified += says_infeasible ? 1 : 0;
    (want.feasible ? feasible : infeasible) += 1;
    REQUIRE(got.feasible == want.feasible);
    REQUIRE(got.active_sets_tried == want.active_sets_tried);
    require_same_solution(got, want, m);
  }
  std::printf("small QP screen: %d of %d infeasible problems certified (%d feasible); %d never-active rows, %d soft rows that must be active\n",
              certified, infeasible, feasible, screened_rows, must_rows);
  CHECK(feasible > 5000);
  CHECK(infeasible > 5000);
  CHECK(certified > infeasible / 2);
  CHECK(screened_rows > 1000);
  CHECK(must_rows > 500);
}

TEST_CASE("small QP: rows in any order, box rows apart, match the former solver to the bit", "[small_qp]") {
  // The enumeration visits only the sets the screen allows (math/small_qp.cpp: every row that
  // must be active, none that is never active, not both bounds of one input) and reports the
  // passing set's position in the full enumeration from its rank. The filters put the box rows
  // last, each input's two bounds next to each other; here the rows are shuffled, so that rows
  // that must or cannot be active fall anywhere, and opposite bounds apart (the solver's second
  // way of excluding them), and every answer must still be the former solver's, effort included.
  test::RandomPoints rng(4242);
  int apart = 0, must_rows = 0, never_rows = 0, feasible = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int nu = 2 + trial % 2;
    const int barriers = 1 + (trial / 2) % 4;
    int soft = 0;
    std::vector<bool> is_soft(static_cast<std::size_t>(barriers));
    for (int j = 0; j < barriers; ++j) soft += (is_soft[static_cast<std::size_t>(j)] = rng.uniform(0, 1) < 0.4) ? 1 : 0;
    const int n = nu + soft, m = barriers + 2 * nu;
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m, n);
    Eigen::VectorXd h = Eigen::VectorXd::Zero(m), weights = Eigen::VectorXd::Ones(n), target = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < nu; ++i) target[i] = rng.uniform(-1.5, 1.5);
    Eigen::VectorXd lo(nu), hi(nu);
    for (int i = 0; i < nu; ++i) {
      lo[i] = -rng.uniform(0.1, 1);
      hi[i] = rng.uniform(0.1, 1);
    }
    int slack = nu;
    for (int j = 0; j < barriers; ++j) {
      const double scale = std::pow(10.0, rng.uniform(-3, 3));
      double best = 0.0, worst = 0.0;
      for (int i = 0; i < nu; ++i) {
        G(j, i) = scale * rng.uniform(-1, 1);
        best += std::max(G(j, i) * lo[i], G(j, i) * hi[i]);
        worst += std::min(G(j, i) * lo[i], G(j, i) * hi[i]);
      }
      // Out of reach of the box (a soft row then must be active), holding all over it (a hard
      // row is then never active), or anywhere.
      const double pick = rng.uniform(0, 1);
      h[j] = pick < 0.3 ? best + scale * rng.uniform(0.01, 1) : pick < 0.5 ? worst - scale * rng.uniform(0.01, 1)
                                                                           : scale * rng.uniform(-1, 1.5);
      if (is_soft[static_cast<std::size_t>(j)]) {
        G(j, slack) = 1.0;
        weights[slack] = std::pow(10.0, rng.uniform(0, 6));
        ++slack;
      }
    }
    for (int i = 0; i < nu; ++i) {
      G(barriers + 2 * i, i) = 1.0;
      h[barriers + 2 * i] = lo[i];
      G(barriers + 2 * i + 1, i) = -1.0;
      h[barriers + 2 * i + 1] = -hi[i];
    }
    std::vector<int> order(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) order[static_cast<std::size_t>(j)] = j;
    for (int j = m - 1; j > 0; --j)
      std::swap(order[static_cast<std::size_t>(j)], order[static_cast<std::size_t>(std::min(j, static_cast<int>(rng.uniform(0, j + 1))))]);
    reference::ReferenceQp ref;
    ref.weights = weights;
    ref.target = target;
    ref.G = Eigen::MatrixXd(m, n);
    ref.h = Eigen::VectorXd(m);
    std::vector<int> row_of(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) {
      ref.G.row(j) = G.row(order[static_cast<std::size_t>(j)]);
      ref.h[j] = h[order[static_cast<std::size_t>(j)]];
      row_of[static_cast<std::size_t>(order[static_cast<std::size_t>(j)])] = j;
    }
    for (int i = 0; i < nu; ++i)
      apart += std::abs(row_of[static_cast<std::size_t>(barriers + 2 * i)] - row_of[static_cast<std::size_t>(barriers + 2 * i + 1)]) > 1 ? 1 : 0;
    const SmallQp qp = as_small_qp(ref);
    const SmallQpScreen sieve = screen(qp);
    for (int j = 0; j < m && !sieve.infeasible; ++j) {
      must_rows += sieve.must_be_active[static_cast<std::size_t>(j)] ? 1 : 0;
      never_rows += sieve.never_active[static_cast<std::size_t>(j)] ? 1 : 0;
    }
    const reference::ReferenceSolution want = reference::solve(ref);
    const SmallQpSolution got = solve(qp);
    INFO("trial " << trial);
    REQUIRE(got.feasible == want.feasible);
    REQUIRE(got.active_sets_tried == want.active_sets_tried);
    feasible += want.feasible ? 1 : 0;
    require_same_solution(got, want, m);
  }
  std::printf("small QP, shuffled rows: %d feasible of 6000; %d input bounds apart, %d rows that must be active, %d never active\n",
              feasible, apart, must_rows, never_rows);
  CHECK(feasible > 1000);
  CHECK(apart > 3000);
  CHECK(must_rows > 500);
  CHECK(never_rows > 1000);
}
