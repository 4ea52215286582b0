// The barriers of issue 7 (control/barriers/): their derivatives against central finite
// differences at random states, and the multi-barrier filter: it keeps every hard barrier's
// condition when the QP is feasible, reports the slack of soft ones, and gives up observability
// before safety when the hard barriers conflict.

#include <catch2/catch.hpp>
#include <Eigen/Cholesky>
#include <cmath>

#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/multi_barrier_filter.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/unicycle.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

struct RandomCase {
  Eigen::Vector4d s;  // [x_r, y_r, psi, v]
  TargetState target;
  Eigen::Vector2d u;
};

RandomCase random_case(test::RandomPoints& rng) {
  RandomCase c;
  c.s = Eigen::Vector4d(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-4, 4), rng.uniform(-0.3, 0.3));
  c.target.position.setZero();
  c.target.velocity = Eigen::Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
  c.target.acceleration = Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01));
  c.u = Eigen::Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.8, 0.8));
  return c;
}

// The relative state and target after time h along x_r' = v_r, psi' = u2, v' = u1, v_ta' = a_ta
// (a straight line in the combined state: enough for a central difference of d/dt at h = 0).
std::pair<Eigen::Vector4d, TargetState> advanced(const RandomCase& c, double h) {
  const Eigen::Vector4d ds(c.s[3] * std::cos(c.s[2]) - c.target.velocity.x(),
                           c.s[3] * std::sin(c.s[2]) - c.target.velocity.y(), c.u[1], c.u[0]);
  TargetState moved = c.target;
  moved.velocity += h * c.target.acceleration;
  return {c.s + h * ds, moved};
}

Feedback feedback_of(const Eigen::Vector4d& s, const TargetState& tg) {
  Feedback fb;
  fb.state = s;
  fb.target = tg;
  fb.covariance = Eigen::Matrix4d::Identity() * 0.01;
  return fb;
}

constexpr BarrierSoftness kHard{false, 1e4};

}  // namespace

TEST_CASE("det_op barrier with a margin: value B - B_min, condition Lf B + Lg B u + gamma (B - B_min)", "[barriers]") {
  test::RandomPoints rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomCase c = random_case(rng);
    const BarrierTerms t = unicycle_barrier(c.s, c.target);
    const UnicycleDetOpBarrier plain(0.1, 0.0, kHard), margin(0.1, 0.02, kHard);
    const Feedback fb = feedback_of(c.s, c.target);
    const BarrierCondition p = plain.condition(fb), m = margin.condition(fb);
    REQUIRE(p.value == t.B);
    REQUIRE(p.drift == t.LfB + 0.1 * t.B);
    REQUIRE(m.value == Approx(t.B - 0.02));
    REQUIRE(m.drift == Approx(t.LfB + 0.1 * (t.B - 0.02)));
    REQUIRE(m.gain == t.LgB);
  }
}

TEST_CASE("inverse condition number: closed-form derivative against finite differences", "[barriers]") {
  test::RandomPoints rng(2);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomCase c = random_case(rng);
    const InverseConditionRate r = unicycle_inverse_condition_rate(c.s, c.target);
    // Away from the kink at D = 0 and the peak at c = 1, where c is not differentiable.
    if (r.c < 1e-3 || r.c > 0.98) continue;
    auto c_at = [&](double h) {
      const auto [s, tg] = advanced(c, h);
      return unicycle_inverse_condition_rate(s, tg).c;
    };
    const double h = 1e-6;
    const double numeric = (c_at(h) - c_at(-h)) / (2 * h);
    INFO("trial " << trial << " c " << r.c);
    REQUIRE(r.drift + r.gain.dot(c.u) == Approx(numeric).epsilon(1e-6).margin(1e-8));
    // c itself is the paper's inverse condition number of O_p.
    const Eigen::Vector2d vr = c.s[3] * Eigen::Vector2d(std::cos(c.s[2]), std::sin(c.s[2])) - c.target.velocity;
    REQUIRE(r.c == Approx(inverse_condition_number_2x2(c.s[0], c.s[1], vr.x(), vr.y())));
    ++checked;
  }
  CHECK(checked > 1500);
}

TEST_CASE("min_range barrier: exponential CBF terms against finite differences", "[barriers]") {
  test::RandomPoints rng(3);
  const double d = 0.3, buffer = 0.03, lambda = 1.2;
  const UnicycleMinRangeBarrier barrier(d, buffer, lambda, kHard);
  for (int trial = 0; trial < 500; ++trial) {
    const RandomCase c = random_case(rng);
    auto h_at = [&](double t) {
      const auto [s, tg] = advanced(c, t);
      return s.head<2>().squaredNorm() - d * d;
    };
    // h' = 2 p_r . v_r at the advanced state, whose difference is h'' at the held input.
    auto hdot_at = [&](double t) {
      const auto [s, tg] = advanced(c, t);
      return 2.0 * s.head<2>().dot(s[3] * Eigen::Vector2d(std::cos(s[2]), std::sin(s[2])) - tg.velocity);
    };
    const double e = 1e-5;
    const double hdot = (h_at(e) - h_at(-e)) / (2 * e);
    const double hddot = (hdot_at(e) - hdot_at(-e)) / (2 * e);
    const BarrierCondition k = barrier.condition(feedback_of(c.s, c.target));
    REQUIRE(k.value == Approx(h_at(0.0)));
    REQUIRE(hdot == Approx(hdot_at(0.0)).epsilon(1e-7).margin(1e-9));
    const double reach = d + buffer;
    const double h_buffered = c.s.head<2>().squaredNorm() - reach * reach;
    // condition = h'' + 2 lambda h' + lambda^2 h_b
    REQUIRE(k.drift + k.gain.dot(c.u) ==
            Approx(hddot + 2 * lambda * hdot + lambda * lambda * h_buffered).epsilon(1e-6).margin(1e-8));
  }
}

TEST_CASE("covariance barrier: h' and h'' through the Riccati equation against finite differences", "[barriers]") {
  test::RandomPoints rng(4);
  const EkfParams ekf;
  const double dt = 0.2, lambda = 0.5, c_max = 0.05;
  const UnicycleCovarianceBarrier barrier(ekf, dt, c_max, lambda, kHard);
  for (int trial = 0; trial < 300; ++trial) {
    RandomCase c = random_case(rng);
    Eigen::Matrix4d L = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j) L(i, j) = rng.uniform(-0.2, 0.2) + (i == j ? 0.3 : 0.0);
    const Eigen::Matrix4d P = L * L.transpose();
    const Eigen::Matrix4d P_dot = barrier.covariance_rate(c.s, P);
    // The state moves along its dynamics with the held input, P along its Riccati rate.
    auto h_at = [&](double t) {
      const Eigen::Matrix4d Pt = P + t * P_dot;
      return c_max - (Pt(0, 0) + Pt(1, 1));
    };
    auto hdot_at = [&](double t) {
      const auto [s, tg] = advanced(c, t);
      const Eigen::Matrix4d Pd = barrier.covariance_rate(s, P + t * P_dot);
      return -(Pd(0, 0) + Pd(1, 1));
    };
    const double e = 1e-6;
    const CovarianceRates r = barrier.rates(c.s, P, c.target);
    INFO("trial " << trial);
    REQUIRE(r.h == Approx(h_at(0.0)));
    REQUIRE(r.h_dot == Approx((h_at(e) - h_at(-e)) / (2 * e)).epsilon(1e-6).margin(1e-9));
    const double hddot = (hdot_at(e) - hdot_at(-e)) / (2 * e);
    REQUIRE(r.h_ddot_drift + r.h_ddot_gain.dot(c.u) == Approx(hddot).epsilon(1e-5).margin(1e-7));
    // The Riccati rate is symmetric, and the input enters h'' (relative degree 2), not h'.
    REQUIRE((P_dot - P_dot.transpose()).norm() <= 1e-12 * (1 + P_dot.norm()));
  }
}

TEST_CASE("the covariance Riccati rate matches the EKF's discrete step over a short interval", "[barriers]") {
  // With Q_c = Q / dt and R_c = R dt, one sample of the discrete EKF (predict then update) moves
  // P by about P' dt when A dt and the gain are small (P much smaller than R): the regime in
  // which the continuous model is the discrete EKF's first-order expansion.
  EkfParams ekf;
  ekf.measurement_std = {1.0, 1.0, 1.0};
  const double dt = 1e-3;
  const UnicycleCovarianceBarrier barrier(ekf, dt, 1.0, 1.0, kHard);
  const Eigen::Vector4d s(2.0, -1.0, 0.4, 0.2);
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity() * 1e-3;
  P(0, 1) = P(1, 0) = 2e-4;
  // Discrete: F = I + A dt, Q = diag(std^2); update with H, R = diag(std^2).
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = -s[3] * std::sin(s[2]);
  A(0, 3) = std::cos(s[2]);
  A(1, 2) = s[3] * std::cos(s[2]);
  A(1, 3) = std::sin(s[2]);
  const Eigen::Matrix4d F = Eigen::Matrix4d::Identity() + A * dt;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) Q(i, i) = std::pow(ekf.process_std[static_cast<std::size_t>(i)], 2);
  Eigen::Matrix4d Pp = F * P * F.transpose() + Q;
  Eigen::Matrix<double, 3, 4> H = Eigen::Matrix<double, 3, 4>::Zero();
  H(0, 0) = s[0] / s.head<2>().norm();
  H(0, 1) = s[1] / s.head<2>().norm();
  H(1, 2) = H(2, 3) = 1.0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) R(i, i) = std::pow(ekf.measurement_std[static_cast<std::size_t>(i)], 2);
  const Eigen::Matrix3d S = H * Pp * H.transpose() + R;
  const Eigen::Matrix<double, 4, 3> K = S.ldlt().solve(H * Pp).transpose();
  const Eigen::Matrix4d Pn = (Eigen::Matrix4d::Identity() - K * H) * Pp;
  const Eigen::Matrix4d rate = (Pn - P) / dt;
  const Eigen::Matrix4d model = barrier.covariance_rate(s, P);
  CHECK((rate - model).norm() <= 0.02 * model.norm());
}

TEST_CASE("multi-barrier filter keeps every hard barrier when the QP is feasible", "[barriers][filter]") {
  test::RandomPoints rng(6);
  BarrierList list;
  list.push_back(std::make_unique<UnicycleDetOpBarrier>(0.1, 0.0, kHard));
  list.push_back(std::make_unique<UnicycleInverseConditionBarrier>(0.1, 0.05, kHard));
  list.push_back(std::make_unique<UnicycleMinRangeBarrier>(0.3, 0.0, 1.0, kHard));
  MultiBarrierFilter filter(std::move(list));
  CHECK(filter.barrier_names() == std::vector<std::string>{"det_op", "inverse_condition", "min_range"});
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  int feasible = 0, active = 0, infeasible = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomCase c = random_case(rng);
    const Feedback fb = feedback_of(c.s, c.target);
    const Eigen::Vector2d u_nom(rng.uniform(-0.3, 0.3), rng.uniform(-0.785, 0.785));
    const FilterResult r = filter.filter(fb, box, u_nom);
    REQUIRE(r.barriers.size() == 3);
    REQUIRE((r.u.array() >= box.lower.array() - 1e-9).all());
    REQUIRE((r.u.array() <= box.upper.array() + 1e-9).all());
    if (r.status == FilterStatus::infeasible) {
      ++infeasible;
      continue;
    }
    ++feasible;
    if (r.status == FilterStatus::active) ++active;
    for (const BarrierReport& b : r.barriers) {
      REQUIRE(b.residual >= -1e-9 * (1.0 + std::abs(b.value)));
      REQUIRE(b.slack == 0.0);
    }
    if (r.status == FilterStatus::inactive) REQUIRE(r.u == u_nom);
  }
  CHECK(feasible > 500);
  CHECK(active > 100);
  CHECK(infeasible > 0);
}

TEST_CASE("a soft barrier reports its slack, and hard ones still hold", "[barriers][filter]") {
  // Heading straight at a static target 0.5 m away at full speed: min_range (hard) needs
  // braking; a soft det_op with a margin it cannot meet (D = 0 on this line) takes a slack.
  TargetState tg{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const Eigen::Vector4d s(0.5, 0.0, M_PI, 0.3);
  BarrierList list;
  list.push_back(std::make_unique<UnicycleDetOpBarrier>(0.1, 0.01, BarrierSoftness{true, 100.0}));
  list.push_back(std::make_unique<UnicycleMinRangeBarrier>(0.3, 0.0, 1.0, kHard));
  MultiBarrierFilter filter(std::move(list));
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  const FilterResult r = filter.filter(feedback_of(s, tg), box, Eigen::Vector2d(0.3, 0.0));
  REQUIRE(r.status == FilterStatus::active);
  const BarrierReport& det = r.barriers[0];
  const BarrierReport& range = r.barriers[1];
  CHECK(det.slack > 0.0);
  CHECK(det.residual == Approx(-det.slack));
  CHECK(det.active);
  CHECK(range.residual >= -1e-12);
  CHECK(range.slack == 0.0);
  CHECK(r.u[0] < 0.0);  // it brakes
}

TEST_CASE("conflicting hard barriers: observability is given up before safety", "[barriers][filter]") {
  // As above, with det_op hard: det_op with a margin cannot hold on the line D = 0 whatever
  // the input, so the QP is infeasible; min_range must still hold.
  TargetState tg{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const Eigen::Vector4d s(0.5, 0.0, M_PI, 0.3);
  BarrierList list;
  list.push_back(std::make_unique<UnicycleDetOpBarrier>(0.1, 0.01, kHard));
  list.push_back(std::make_unique<UnicycleMinRangeBarrier>(0.3, 0.0, 1.0, kHard));
  MultiBarrierFilter filter(std::move(list));
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  const FilterResult r = filter.filter(feedback_of(s, tg), box, Eigen::Vector2d(0.3, 0.0));
  REQUIRE(r.status == FilterStatus::infeasible);
  CHECK(r.barriers[0].residual < 0.0);
  CHECK(r.barriers[1].residual >= -1e-9);
}

TEST_CASE("det_op alone without margin gives exactly the single-halfspace filter", "[barriers][filter]") {
  test::RandomPoints rng(8);
  BarrierList list;
  list.push_back(std::make_unique<UnicycleDetOpBarrier>(0.1, 0.0, kHard));
  MultiBarrierFilter filter(std::move(list));
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  for (int trial = 0; trial < 500; ++trial) {
    const RandomCase c = random_case(rng);
    const BarrierTerms t = unicycle_barrier(c.s, c.target);
    HalfspaceBoxQp qp;
    qp.nominal = c.u.cwiseMin(0.3).cwiseMax(-0.3);
    qp.weights = Eigen::Vector2d::Ones();
    qp.a = t.LgB;
    qp.b = -t.LfB - 0.1 * t.B;
    qp.lower = box.lower;
    qp.upper = box.upper;
    const HalfspaceBoxQpSolution ref = solve(qp);
    const FilterResult r = filter.filter(feedback_of(c.s, c.target), box, qp.nominal);
    REQUIRE(r.u == ref.u);
    REQUIRE(r.residual == ref.residual);
    REQUIRE(r.barrier == t.B);
  }
}
