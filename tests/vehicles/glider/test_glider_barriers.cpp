// The glider's barriers beyond the paper's: the relative acceleration they all rest
// on against the model, each derivative against finite differences along the model's flow
// (or, for the covariance, along the Riccati equation), and the several-barrier filter against
// a brute-force search, with soft barriers reporting their slack.

#include <catch2/catch.hpp>
#include <cmath>
#include <Eigen/Geometry>
#include <limits>

#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/vehicles/glider/glider_ekf.hpp"
#include "obs_track/estimation/position_covariance_model.hpp"
#include "obs_track/vehicles/glider/glider_relative_motion.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "barrier_test_support.hpp"
#include "glider_test_support.hpp"

using namespace obs_track;

namespace {

// The relative state tau seconds later (or earlier, tau < 0) along the model's flow under the
// held input, by RK4 with small steps; the target moves with constant acceleration.
struct RelativeState {
  Eigen::Vector3d position, velocity;  // tracker minus target, inertial (z: depth below the target)
};

RelativeState flow(const GliderParams& p, const test::RandomGliderCase& c, const GliderInput& u, double tau) {
  double x[kGliderStateSize];
  pack_glider_state(c.state, x);
  const int n = 200;
  const double h = tau / n;
  double k1[kGliderStateSize], k2[kGliderStateSize], k3[kGliderStateSize], k4[kGliderStateSize],
      y[kGliderStateSize];
  for (int step = 0; step < n; ++step) {
    glider_derivative(p, x, u, k1);
    for (int i = 0; i < kGliderStateSize; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    glider_derivative(p, y, u, k2);
    for (int i = 0; i < kGliderStateSize; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    glider_derivative(p, y, u, k3);
    for (int i = 0; i < kGliderStateSize; ++i) y[i] = x[i] + h * k3[i];
    glider_derivative(p, y, u, k4);
    for (int i = 0; i < kGliderStateSize; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  const GliderState s = unpack_glider_state(x);
  const Eigen::Vector2d tp = c.target.position + tau * c.target.velocity + 0.5 * tau * tau * c.target.acceleration;
  const Eigen::Vector2d tv = c.target.velocity + tau * c.target.acceleration;
  RelativeState r;
  r.position = Eigen::Vector3d(s.position.x() - tp.x(), s.position.y() - tp.y(), s.position.z() - c.target.depth);
  const Eigen::Vector3d v = s.rotation * s.velocity;
  r.velocity = Eigen::Vector3d(v.x() - tv.x(), v.y() - tv.y(), v.z());
  return r;
}

GliderInput random_input(test::RandomPoints& rng) {
  return {rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78)};
}

Eigen::Vector3d as_vector(const GliderInput& u) { return Eigen::Vector3d(u.m0, u.rp1, u.delta); }

BarrierCondition condition(const Barrier& b, const GliderParams& p, const Feedback& fb) {
  return test::condition_at(b, Glider(p), fb);
}

std::shared_ptr<const PositionCovarianceModel> covariance_model(const GliderEkfParams& ekf, double dt) {
  const GliderEkf estimator(ekf, Eigen::Vector2d::Zero(), 0.0);
  return std::dynamic_pointer_cast<const PositionCovarianceModel>(estimator.covariance_model(dt));
}

}  // namespace

TEST_CASE("glider relative acceleration: exact in m0 and delta, and the flow's", "[glider][barrier]") {
  const GliderParams p;
  test::RandomPoints rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const GliderInput u = random_input(rng);
    const RelativeMotion m = glider_relative_motion(p, test::glider_feedback(c));
    // The same as the model's acceleration at this input: the decomposition is exact.
    const Eigen::Matrix3d& R = c.state.rotation;
    const Eigen::Vector3d v_dot = glider_accelerations(p, R, c.state.velocity, c.state.rate, u).v_dot;
    const Eigen::Vector3d direct =
        R * (c.state.rate.cross(c.state.velocity) + v_dot) -
        Eigen::Vector3d(c.target.acceleration.x(), c.target.acceleration.y(), 0.0);
    REQUIRE((m.acceleration_at(as_vector(u)) - direct).norm() <= 1e-12 * (1.0 + direct.norm()));
    // And the rate of the relative velocity along the flow.
    const double e = 1e-4;
    const Eigen::Vector3d numeric = (flow(p, c, u, e).velocity - flow(p, c, u, -e).velocity) / (2 * e);
    REQUIRE((m.acceleration_at(as_vector(u)) - numeric).norm() <= 1e-6 * (1.0 + numeric.norm()));
    REQUIRE((m.velocity - flow(p, c, u, 0.0).velocity).norm() <= 1e-12);
  }
}

TEST_CASE("glider inverse_condition barrier: derivative against central differences", "[glider][barrier]") {
  const GliderParams p;
  test::RandomPoints rng(32);
  const double gamma = 0.5, threshold = 0.1;
  const InverseConditionBarrier barrier(gamma, threshold, BarrierSoftness{});
  auto c_at = [](const RelativeState& r) {
    return inverse_condition_number_2x2(r.position.x(), r.position.y(), r.velocity.x(), r.velocity.y());
  };
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const GliderInput u = random_input(rng);
    const BarrierCondition k = condition(barrier, p, test::glider_feedback(c));
    REQUIRE(k.gain[1] == 0.0);
    const double value = c_at(flow(p, c, u, 0.0));
    REQUIRE(k.value == Approx(value - threshold).margin(1e-12));
    // Away from the kinks (D = 0, c = 1) the derivative is smooth.
    if (value < 1e-3 || value > 0.99) continue;
    const double e = 1e-4;
    const double numeric = (c_at(flow(p, c, u, e)) - c_at(flow(p, c, u, -e))) / (2 * e);
    const double analytic = k.at(as_vector(u)) - gamma * k.value;
    REQUIRE(analytic == Approx(numeric).epsilon(1e-4).margin(1e-7));
    ++checked;
  }
  CHECK(checked > 200);
}

TEST_CASE("glider min_range barrier: second derivative of the 3D distance", "[glider][barrier]") {
  const GliderParams p;
  test::RandomPoints rng(33);
  const double d = 0.3;
  // rate 0 and no buffer: the condition is h'' itself.
  const MinRangeBarrier barrier(d, 0.0, 0.0, BarrierSoftness{});
  REQUIRE(barrier.safety());
  auto h_at = [&](const RelativeState& r) { return r.position.squaredNorm() - d * d; };
  for (int trial = 0; trial < 200; ++trial) {
    test::RandomGliderCase c = test::random_glider_case(rng);
    c.target.depth = rng.uniform(0.0, 4.0);
    const GliderInput u = random_input(rng);
    const BarrierCondition k = condition(barrier, p, test::glider_feedback(c));
    REQUIRE(k.value == Approx(h_at(flow(p, c, u, 0.0))).epsilon(1e-12));
    const double e = 1e-3;
    const double numeric = (h_at(flow(p, c, u, e)) - 2 * h_at(flow(p, c, u, 0.0)) + h_at(flow(p, c, u, -e))) / (e * e);
    REQUIRE(k.at(as_vector(u)) == Approx(numeric).epsilon(1e-4).margin(1e-6));
  }
  // The buffer and the rate enter as the exponential CBF's lower-order terms.
  const test::RandomGliderCase c = test::random_glider_case(rng);
  const Feedback fb = test::glider_feedback(c);
  const MinRangeBarrier ecbf(d, 0.05, 2.0, BarrierSoftness{});
  const RelativeMotion m = glider_relative_motion(p, fb);
  const double h_dot = 2.0 * m.position.dot(m.velocity);
  const double h_b = m.position.squaredNorm() - 0.35 * 0.35;
  const Eigen::Vector3d u(0.05, 0.0, 0.3);
  REQUIRE(condition(ecbf, p, fb).at(u) == Approx(condition(barrier, p, fb).at(u) + 4.0 * h_dot + 4.0 * h_b).epsilon(1e-12));
  REQUIRE(condition(ecbf, p, fb).value == Approx(condition(barrier, p, fb).value).epsilon(1e-15));
}

TEST_CASE("glider covariance barrier: three derivatives through the Riccati equation", "[glider][barrier]") {
  const GliderParams p;
  GliderEkfParams ekf;
  const double dt = 0.2, trace_max = 0.02;
  const auto barrier = covariance_model(ekf, dt);
  test::RandomPoints rng(34);
  for (int trial = 0; trial < 100; ++trial) {
    // A relative trajectory with constant acceleration a, and P along the Riccati equation.
    const Eigen::Vector3d p0(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-2, 2));
    const Eigen::Vector3d v0(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.05, 0.05));
    const Eigen::Vector3d a(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.01, 0.01));
    Eigen::Matrix2d P0;
    const double s1 = rng.uniform(0.03, 0.15), s2 = rng.uniform(0.03, 0.15), rho = rng.uniform(-0.5, 0.5);
    P0 << s1 * s1, rho * s1 * s2, rho * s1 * s2, s2 * s2;
    auto h_at = [&](double tau) {
      const int n = 400;
      const double step = tau / n;
      Eigen::Matrix2d P = P0;
      auto pos = [&](double t) { return Eigen::Vector3d(p0 + v0 * t + 0.5 * a * t * t); };
      for (int i = 0; i < n; ++i) {
        const double t = i * step;
        const Eigen::Matrix2d k1 = barrier->covariance_rate(pos(t), P);
        const Eigen::Matrix2d k2 = barrier->covariance_rate(pos(t + 0.5 * step), P + 0.5 * step * k1);
        const Eigen::Matrix2d k3 = barrier->covariance_rate(pos(t + 0.5 * step), P + 0.5 * step * k2);
        const Eigen::Matrix2d k4 = barrier->covariance_rate(pos(t + step), P + step * k3);
        P += step / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      return trace_max - P.trace();
    };
    const TraceRates r = barrier->rates(p0, v0, P0);
    REQUIRE(r.order == 3);
    REQUIRE(trace_max + r.g[0] == Approx(h_at(0.0)).epsilon(1e-14));
    const double e = 2e-3;
    const double f2 = h_at(2 * e), f1 = h_at(e), f0 = h_at(0.0), m1 = h_at(-e), m2 = h_at(-2 * e);
    const double d1 = (-f2 + 8 * f1 - 8 * m1 + m2) / (12 * e);
    const double d2 = (-f2 + 16 * f1 - 30 * f0 + 16 * m1 - m2) / (12 * e * e);
    const double d3 = (f2 - 2 * f1 + 2 * m1 - m2) / (2 * e * e * e);
    const double h3 = r.drift + r.acceleration_weight.dot(a);
    INFO("trial " << trial << " h' " << r.g[1] << " / " << d1 << ", h'' " << r.g[2] << " / " << d2 << ", h''' " << h3
                  << " / " << d3);
    REQUIRE(r.g[1] == Approx(d1).epsilon(1e-6).margin(1e-10));
    REQUIRE(r.g[2] == Approx(d2).epsilon(1e-4).margin(1e-8));
    REQUIRE(h3 == Approx(d3).epsilon(2e-3).margin(1e-6 * (1.0 + std::abs(r.g[2]))));
  }
}

TEST_CASE("glider covariance barrier: the condition is the triple-pole ECBF on the flow's acceleration",
          "[glider][barrier]") {
  const GliderParams p;
  const GliderEkfParams ekf;
  const double lambda = 0.7;
  const auto model = covariance_model(ekf, 0.2);
  const CovarianceBarrier barrier(model, 0.02, lambda, BarrierSoftness{true, 10.0});
  test::RandomPoints rng(35);
  for (int trial = 0; trial < 50; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    Feedback fb = test::glider_feedback(c);
    fb.covariance = Eigen::Matrix2d::Identity() * rng.uniform(0.001, 0.05);
    const RelativeMotion m = glider_relative_motion(p, fb);
    const TraceRates r = model->rates(m.position, m.velocity, fb.covariance);
    const GliderInput u = random_input(rng);
    const BarrierCondition k = condition(barrier, p, fb);
    const double expected = r.drift + r.acceleration_weight.dot(m.acceleration_at(as_vector(u))) +
                            3 * lambda * r.g[2] + 3 * lambda * lambda * r.g[1] + lambda * lambda * lambda * (0.02 + r.g[0]);
    REQUIRE(k.at(as_vector(u)) == Approx(expected).epsilon(1e-10).margin(1e-14));
    REQUIRE(k.value == 0.02 + r.g[0]);
  }
}

TEST_CASE("glider filter with several barriers: feasible, optimal against a grid, slack reported",
          "[glider][barrier]") {
  const GliderParams p;
  const Glider vehicle(p);
  const double gamma = 0.5;
  test::RandomPoints rng(36);
  int active = 0, soft_used = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const bool soft_range = trial % 2 == 1;
    BarrierList list;
    list.push_back(std::make_unique<DetOpBarrier>(gamma, 0.0, BarrierSoftness{}));
    list.push_back(std::make_unique<MinRangeBarrier>(1.0, 0.0, 1.0, BarrierSoftness{soft_range, 100.0}));
    std::vector<BarrierCondition> conds;
    test::RandomGliderCase c = test::random_glider_case(rng);
    // Close to the target, so that min_range matters.
    c.state.position.head<2>() *= 0.3;
    c.target.depth = c.state.position.z() + rng.uniform(-0.5, 0.5);
    const Feedback fb = test::glider_feedback(c);
    for (const auto& b : list) conds.push_back(test::condition_at(*b, vehicle, fb));
    CbfSolverParams settings;
    settings.weighting = InputWeighting::box;
    CbfFilter filter(std::move(list), vehicle, settings);
    REQUIRE(filter.barrier_names() == std::vector<std::string>{"det_op", "min_range"});
    const InputBox box = vehicle.input_box(fb, 0.2);
    const Eigen::Vector3d u_nom(rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78));
    const FilterResult r = filter.filter(fb, box, u_nom);
    INFO("u " << r.u.transpose() << " box " << box.lower.transpose() << " / " << box.upper.transpose() << " status "
              << static_cast<int>(r.status));
    REQUIRE(r.barriers.size() == 2);
    REQUIRE((r.u.array() >= box.lower.array() - 1e-12).all());
    REQUIRE((r.u.array() <= box.upper.array() + 1e-12).all());
    REQUIRE(r.u[1] == u_nom[1]);
    for (std::size_t j = 0; j < 2; ++j) REQUIRE(r.barriers[j].residual == Approx(conds[j].at(r.u)).margin(1e-15));
    if (r.status == FilterStatus::inactive) {
      REQUIRE(r.u == u_nom);
      REQUIRE(conds[0].at(u_nom) >= 0.0);
      REQUIRE(conds[1].at(u_nom) >= 0.0);
      continue;
    }
    if (r.status == FilterStatus::infeasible) continue;
    ++active;
    auto reach = [&](const BarrierCondition& k) {
      return std::max({std::abs(k.gain[0]) * 0.1, std::abs(k.gain[2]) * box.upper[2],
                       std::abs(k.curvature(2, 2)) * box.upper[2] * box.upper[2]});
    };
    REQUIRE(r.barriers[0].residual >= -1e-9 * reach(conds[0]));
    if (!soft_range) {
      REQUIRE(r.barriers[1].residual >= -1e-9 * reach(conds[1]));
      REQUIRE(r.barriers[1].slack == 0.0);
    } else {
      REQUIRE(r.barriers[1].slack == Approx(std::max(0.0, -r.barriers[1].residual)).margin(1e-15));
      if (r.barriers[1].slack > 0.0) ++soft_used;
    }
    // The grid's best feasible point (soft rows as their penalty) is no better than the filter's.
    auto cost = [&](double m0, double d) {
      double f = std::pow((m0 - u_nom[0]) / 0.1, 2) + std::pow((d - u_nom[2]) / box.upper[2], 2);
      if (soft_range) f += 100.0 * std::pow(std::max(0.0, -conds[1].at(Eigen::Vector3d(m0, 0.0, d))), 2);
      return f;
    };
    double best = std::numeric_limits<double>::infinity();
    const int n = 300;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector3d u(box.lower[0] + (box.upper[0] - box.lower[0]) * i / n, 0.0,
                                box.lower[2] + (box.upper[2] - box.lower[2]) * j / n);
        if (conds[0].at(u) < 0.0) continue;
        if (!soft_range && conds[1].at(u) < 0.0) continue;
        best = std::min(best, cost(u[0], u[2]));
      }
    }
    INFO("trial " << trial << " status " << static_cast<int>(r.status) << " cost " << cost(r.u[0], r.u[2])
                  << " grid " << best);
    REQUIRE(cost(r.u[0], r.u[2]) <= best + 1e-6);
  }
  CHECK(active >= 20);
  CHECK(soft_used >= 3);
}

TEST_CASE("det_op with input turn_rate: D' of the steady turn the tail angle commands", "[glider][barrier][turn_rate]") {
  // Independently of the barrier's algebra: turn the horizontal velocity by the steady turn
  // rate G V_h delta over a short step h and difference D; the condition's gain on delta is
  // 2 D times that rate's effect on D', and the drift holds the target's acceleration and gamma B.
  const GliderParams model;
  const double gamma = 0.5, G = 1.9, h = 1e-6;
  const DetOpBarrier barrier(gamma, 0.0, BarrierSoftness{}, DetOpInput::turn_rate, G);
  test::RandomPoints rng(91);
  for (int trial = 0; trial < 20; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const Feedback fb = test::glider_feedback(c);
    const Eigen::Vector2d rel = c.state.position.head<2>();
    const Eigen::Vector2d vh = (c.state.rotation * c.state.velocity).head<2>();
    auto D_after = [&](double delta) {
      const double turn = G * vh.norm() * delta * h;  // the heading change over h
      const Eigen::Vector2d vh_next = Eigen::Rotation2Dd(turn) * vh;
      const Eigen::Vector2d vt_next = c.target.velocity + c.target.acceleration * h;
      const Eigen::Vector2d rel_next = rel + (vh - c.target.velocity) * h;
      const Eigen::Vector2d vel_next = vh_next - vt_next;
      return rel_next.x() * vel_next.y() - rel_next.y() * vel_next.x();
    };
    const Eigen::Vector2d vel = vh - c.target.velocity;
    const double D = rel.x() * vel.y() - rel.y() * vel.x();
    const double D_rate_0 = (D_after(0.0) - D) / h, D_rate_1 = (D_after(1.0) - D) / h;
    const BarrierCondition k = condition(barrier, model, fb);
    CHECK(k.value == Approx(D * D));
    CHECK(k.gain[0] == 0.0);
    CHECK(k.gain[1] == 0.0);
    CHECK(k.gain[2] == Approx(2.0 * D * (D_rate_1 - D_rate_0)).epsilon(1e-4).margin(1e-9));
    CHECK(k.drift == Approx(2.0 * D * D_rate_0 + gamma * D * D).epsilon(1e-4).margin(1e-9));
    CHECK((k.affine() || k.curvature.isZero()));  // affine in delta: no drag term
  }
  // The paper's barrier stays the default.
  CHECK(DetOpBarrierParams{}.input == DetOpInput::acceleration);
}
