// The barriers of their derivatives against central finite
// differences at random states, and the CBF filter: it keeps every hard barrier's
// condition when the QP is feasible, reports the slack of soft ones, and gives up observability
// before safety when the hard barriers conflict.

#include <catch2/catch.hpp>
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/estimation/heading_speed_covariance_model.hpp"
#include "obs_track/vehicles/unicycle/unicycle_ekf.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"
#include "barrier_test_support.hpp"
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

const Unicycle& unicycle() {
  static const Unicycle vehicle{UnicycleParams{}};
  return vehicle;
}

BarrierCondition condition(const Barrier& b, const Feedback& fb) { return test::condition_at(b, unicycle(), fb); }

// The unicycle EKF's covariance model at sample time dt.
std::shared_ptr<const HeadingSpeedCovarianceModel> covariance_model(const EkfParams& ekf, double dt) {
  const UnicycleEkf estimator(ekf, UnicycleParams{}.speed_max, Eigen::Vector4d::Zero());
  return std::dynamic_pointer_cast<const HeadingSpeedCovarianceModel>(estimator.covariance_model(dt));
}

// inverse_condition with gamma 0 and threshold 0: value c, condition dc/dt.
BarrierCondition inverse_condition_rate(const Eigen::Vector4d& s, const TargetState& tg) {
  const InverseConditionBarrier b(0.0, 0.0, kHard);
  Feedback fb;
  fb.state = s;
  fb.target = tg;
  return condition(b, fb);
}

}  // namespace

TEST_CASE("det_op barrier with a margin: value B - B_min, condition Lf B + Lg B u + gamma (B - B_min)", "[barriers]") {
  test::RandomPoints rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomCase c = random_case(rng);
    const BarrierTerms t = unicycle_barrier(c.s, c.target);
    const DetOpBarrier plain(0.1, 0.0, kHard), margin(0.1, 0.02, kHard);
    const Feedback fb = feedback_of(c.s, c.target);
    const BarrierCondition p = condition(plain, fb), m = condition(margin, fb);
    // The barrier written on the relative motion equals the closed form of Eq. (17) up to rounding.
    REQUIRE(p.value == t.B);
    REQUIRE(p.drift == Approx(t.LfB + 0.1 * t.B).epsilon(1e-12).margin(1e-15));
    REQUIRE(m.value == Approx(t.B - 0.02));
    REQUIRE(m.drift == Approx(t.LfB + 0.1 * (t.B - 0.02)).epsilon(1e-12).margin(1e-15));
    for (int i = 0; i < 2; ++i) REQUIRE(m.gain[i] == Approx(t.LgB[i]).epsilon(1e-12).margin(1e-15));
  }
}

TEST_CASE("inverse condition number: closed-form derivative against finite differences", "[barriers]") {
  test::RandomPoints rng(2);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomCase c = random_case(rng);
    const BarrierCondition r = inverse_condition_rate(c.s, c.target);
    // Away from the kink at D = 0 and the peak at c = 1, where c is not differentiable.
    if (r.value < 1e-3 || r.value > 0.98) continue;
    auto c_at = [&](double h) {
      const auto [s, tg] = advanced(c, h);
      return inverse_condition_rate(s, tg).value;
    };
    const double h = 1e-6;
    const double numeric = (c_at(h) - c_at(-h)) / (2 * h);
    INFO("trial " << trial << " c " << r.value);
    REQUIRE(r.drift + r.gain.dot(c.u) == Approx(numeric).epsilon(1e-6).margin(1e-8));
    // c itself is the paper's inverse condition number of O_p.
    const Eigen::Vector2d vr = c.s[3] * Eigen::Vector2d(std::cos(c.s[2]), std::sin(c.s[2])) - c.target.velocity;
    REQUIRE(r.value == Approx(inverse_condition_number_2x2(c.s[0], c.s[1], vr.x(), vr.y())));
    ++checked;
  }
  CHECK(checked > 1500);
}

TEST_CASE("min_range barrier: exponential CBF terms against finite differences", "[barriers]") {
  test::RandomPoints rng(3);
  const double d = 0.3, buffer = 0.03, lambda = 1.2;
  const MinRangeBarrier barrier(d, buffer, lambda, kHard);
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
    const BarrierCondition k = condition(barrier, feedback_of(c.s, c.target));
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
  const auto model = covariance_model(ekf, dt);
  const CovarianceBarrier barrier(model, c_max, lambda, kHard);
  for (int trial = 0; trial < 300; ++trial) {
    RandomCase c = random_case(rng);
    Eigen::Matrix4d L = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j) L(i, j) = rng.uniform(-0.2, 0.2) + (i == j ? 0.3 : 0.0);
    const Eigen::Matrix4d P = L * L.transpose();
    const Eigen::Matrix4d P_dot = model->covariance_rate(c.s, P);
    // The state moves along its dynamics with the held input, P along its Riccati rate.
    auto h_at = [&](double t) {
      const Eigen::Matrix4d Pt = P + t * P_dot;
      return c_max - (Pt(0, 0) + Pt(1, 1));
    };
    auto hdot_at = [&](double t) {
      const auto [s, tg] = advanced(c, t);
      const Eigen::Matrix4d Pd = model->covariance_rate(s, P + t * P_dot);
      return -(Pd(0, 0) + Pd(1, 1));
    };
    const double e = 1e-6;
    Feedback fb = feedback_of(c.s, c.target);
    fb.covariance = P;
    const TraceRates r = model->rates(fb, unicycle().relative_motion(fb));
    INFO("trial " << trial);
    REQUIRE(r.order == 2);
    REQUIRE(c_max + r.g[0] == Approx(h_at(0.0)));
    REQUIRE(r.g[1] == Approx((h_at(e) - h_at(-e)) / (2 * e)).epsilon(1e-6).margin(1e-9));
    const double hddot = (hdot_at(e) - hdot_at(-e)) / (2 * e);
    REQUIRE(r.drift + r.gain.dot(c.u) == Approx(hddot).epsilon(1e-5).margin(1e-7));
    // The barrier's condition is the double-pole exponential CBF on them.
    const BarrierCondition k = condition(barrier, fb);
    REQUIRE(k.drift + k.gain.dot(c.u) ==
            Approx(hddot + 2 * lambda * r.g[1] + lambda * lambda * (c_max + r.g[0])).epsilon(1e-5).margin(1e-7));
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
  const auto barrier = covariance_model(ekf, dt);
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
  const Eigen::Matrix4d model = barrier->covariance_rate(s, P);
  CHECK((rate - model).norm() <= 0.02 * model.norm());
}

TEST_CASE("CBF filter keeps every hard barrier when the QP is feasible", "[barriers][filter]") {
  test::RandomPoints rng(6);
  BarrierList list;
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.0, kHard));
  list.push_back(std::make_unique<InverseConditionBarrier>(0.1, 0.05, kHard));
  list.push_back(std::make_unique<MinRangeBarrier>(0.3, 0.0, 1.0, kHard));
  CbfFilter filter(std::move(list), unicycle());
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
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.01, BarrierSoftness{true, 100.0}));
  list.push_back(std::make_unique<MinRangeBarrier>(0.3, 0.0, 1.0, kHard));
  CbfFilter filter(std::move(list), unicycle());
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
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.01, kHard));
  list.push_back(std::make_unique<MinRangeBarrier>(0.3, 0.0, 1.0, kHard));
  CbfFilter filter(std::move(list), unicycle());
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  const FilterResult r = filter.filter(feedback_of(s, tg), box, Eigen::Vector2d(0.3, 0.0));
  REQUIRE(r.status == FilterStatus::infeasible);
  CHECK(r.barriers[0].residual < 0.0);
  CHECK(r.barriers[1].residual >= -1e-9);
}

TEST_CASE("det_op alone without margin gives exactly the single-halfspace filter", "[barriers][filter]") {
  test::RandomPoints rng(8);
  BarrierList list;
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.0, kHard));
  CbfFilter filter(std::move(list), unicycle());
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  for (int trial = 0; trial < 500; ++trial) {
    const RandomCase c = random_case(rng);
    const BarrierTerms t = unicycle_barrier(c.s, c.target);
    const Eigen::Vector2d nominal = c.u.cwiseMin(0.3).cwiseMax(-0.3);
    const FilterResult r = filter.filter(feedback_of(c.s, c.target), box, nominal);
    const BarrierCondition& k = filter.last_conditions()[0];
    HalfspaceBoxQp qp;
    qp.nominal = nominal;
    qp.weights = Eigen::Vector2d::Ones();
    qp.a = k.gain;
    qp.b = -k.drift;
    qp.lower = box.lower;
    qp.upper = box.upper;
    const HalfspaceBoxQpSolution ref = solve(qp);
    REQUIRE(r.u == ref.u);
    REQUIRE(r.residual == ref.residual);
    REQUIRE(r.barrier == t.B);
    REQUIRE(r.solve.status == SolverStatus::none);  // exact: no iterative solve
  }
}

TEST_CASE("CBF filter on affine rows: the exact QP against a brute-force grid", "[barriers][filter]") {
  // det_op, inverse_condition and a soft min_range: the QP's cost is the least over a fine grid
  // of the box of the points that meet every hard row (each soft row's slack at its optimum).
  test::RandomPoints rng(9);
  BarrierList list;
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.0, kHard));
  list.push_back(std::make_unique<InverseConditionBarrier>(0.1, 0.05, kHard));
  list.push_back(std::make_unique<MinRangeBarrier>(0.3, 0.0, 1.0, BarrierSoftness{true, 50.0}));
  CbfFilter filter(std::move(list), unicycle());
  InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const RandomCase c = random_case(rng);
    const Eigen::Vector2d u_nom(rng.uniform(-0.3, 0.3), rng.uniform(-0.785, 0.785));
    const FilterResult r = filter.filter(feedback_of(c.s, c.target), box, u_nom);
    if (r.status == FilterStatus::infeasible) continue;
    const std::vector<BarrierCondition>& k = filter.last_conditions();
    auto cost = [&](const Eigen::Vector2d& u, bool& ok) {
      ok = true;
      double f = (u - u_nom).squaredNorm();
      for (std::size_t j = 0; j < 2; ++j) ok = ok && k[j].at(u) >= -1e-12;
      const double s = std::max(0.0, -k[2].at(u));
      return f + 50.0 * s * s;
    };
    bool ok = false;
    const double filtered = cost(r.u, ok);
    REQUIRE(ok);
    double best = std::numeric_limits<double>::infinity();
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector2d u(-0.3 + 0.6 * i / n, -0.785 + 1.57 * j / n);
        const double f = cost(u, ok);
        if (ok) best = std::min(best, f);
      }
    // No grid point is cheaper (beyond the grid's resolution).
    REQUIRE(filtered <= best + 1e-9);
    ++compared;
  }
  CHECK(compared > 30);
}
