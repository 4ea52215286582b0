// The glider's observability barrier (paper Eq. 22, docs/model/glider.md, "Barrier"): its time derivative against
// central finite differences along the model's flow at random states, and the SLSQP filter
// against a brute-force search.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "barrier_test_support.hpp"
#include "glider_test_support.hpp"

using namespace obs_track;
using Index = GliderFeedbackIndex;

namespace {

// B after moving the combined state (relative position, R, v, omega, target velocity) by h
// along its time derivative under input u.
double barrier_after(const GliderParams& p, const test::RandomGliderCase& c, const GliderInput& u, double h) {
  double x[kGliderStateSize], dx[kGliderStateSize];
  const GliderState& s = c.state;
  pack_glider_state(s, x);
  glider_derivative(p, x, u, dx);
  for (int i = 0; i < kGliderStateSize; ++i) x[i] += h * dx[i];
  const GliderState moved = unpack_glider_state(x);
  // The relative position also moves with the target: x_r' = (R v)_x - v_xta.
  const Eigen::Vector2d rel = moved.position.head<2>() - h * c.target.velocity;
  const Eigen::Vector2d vt = c.target.velocity + h * c.target.acceleration;
  const Eigen::Vector2d vr = (moved.rotation * moved.velocity).head<2>() - vt;
  const double D = rel.x() * vr.y() - rel.y() * vr.x();
  return D * D;
}

// det_op on the glider with gamma and margin (the barrier's condition at the feedback).
BarrierCondition det_op(const GliderParams& p, const Feedback& fb, double gamma, double margin = 0.0) {
  const Glider vehicle(p);
  return test::condition_at(DetOpBarrier(gamma, margin, BarrierSoftness{}), vehicle, fb);
}

// The glider's settings: each input weighted by its bound.
CbfSolverParams box_weighted() {
  CbfSolverParams s;
  s.weighting = InputWeighting::box;
  return s;
}

}  // namespace

TEST_CASE("glider barrier derivative matches central differences at random states", "[glider][barrier]") {
  const GliderParams p;
  test::RandomPoints rng(21);
  for (int trial = 0; trial < 300; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const GliderInput u{rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78)};
    const double gamma = 0.5;
    const BarrierCondition k = det_op(p, test::glider_feedback(c), gamma);
    const double h = 1e-6;
    const double numeric = (barrier_after(p, c, u, h) - barrier_after(p, c, u, -h)) / (2 * h);
    const double analytic = k.at(Eigen::Vector3d(u.m0, u.rp1, u.delta)) - gamma * k.value;
    REQUIRE(analytic == Approx(numeric).epsilon(1e-5).margin(1e-9 * (1.0 + std::abs(k.value))));
    REQUIRE(k.gain[1] == 0.0);
    // r_p1 does not enter: the same derivative at another movable-mass position.
    GliderInput u2 = u;
    u2.rp1 = -u.rp1;
    const double numeric2 = (barrier_after(p, c, u2, h) - barrier_after(p, c, u2, -h)) / (2 * h);
    REQUIRE(numeric2 == Approx(numeric).epsilon(1e-5).margin(1e-9));
  }
}

TEST_CASE("glider CBF filter: SLSQP against a brute-force search", "[glider][barrier]") {
  const GliderParams p;
  Glider vehicle(p);
  BarrierList list;
  list.push_back(std::make_unique<DetOpBarrier>(0.5, 0.0, BarrierSoftness{}));
  // With the re-solve on the grid after an SLSQP error (filter.solver.grid_on_solver_error, off by
  // default so that the paper's cases keep the old fallback): then the filter is optimal.
  CbfSolverParams settings = box_weighted();
  settings.grid_on_solver_error = true;
  CbfFilter filter(std::move(list), vehicle, settings);
  test::RandomPoints rng(8);
  int active = 0, infeasible = 0, errors = 0;
  for (int trial = 0; trial < 400 && active < 40; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const Feedback fb = test::glider_feedback(c);
    const InputBox box = vehicle.input_box(fb, 0.2);
    const Eigen::Vector3d u_nom(rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78));
    const FilterResult r = filter.filter(fb, box, u_nom);
    const BarrierCondition cond = filter.last_conditions()[0];
    auto value = [&](double m0, double d) { return cond.at(Eigen::Vector3d(m0, u_nom[1], d)); };
    REQUIRE((r.u.array() >= box.lower.array() - 1e-12).all());
    REQUIRE((r.u.array() <= box.upper.array() + 1e-12).all());
    REQUIRE(r.u[1] == u_nom[1]);  // the movable mass is never changed
    if (r.status == FilterStatus::inactive) {
      REQUIRE(r.u == u_nom);
      continue;
    }
    const double scale = std::max({std::abs(cond.drift), std::abs(cond.gain[0]) * 0.1, std::abs(cond.gain[2]) * 0.785});
    auto cost = [&](double m0, double d) {
      return std::pow((m0 - u_nom[0]) / 0.1, 2) + std::pow((d - u_nom[2]) / box.upper[2], 2);
    };
    double best = std::numeric_limits<double>::infinity(), best_c = -best;
    const int n = 500;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const double m0 = box.lower[0] + (box.upper[0] - box.lower[0]) * i / n;
        const double d = box.lower[2] + (box.upper[2] - box.lower[2]) * j / n;
        best_c = std::max(best_c, value(m0, d));
        if (value(m0, d) >= 0.0) best = std::min(best, cost(m0, d));
      }
    }
    if (r.status == FilterStatus::infeasible) {
      ++infeasible;
      REQUIRE(best_c < 0.0);
      REQUIRE(value(r.u[0], r.u[2]) >= best_c - 1e-12 * scale);
    } else {
      ++active;
      REQUIRE(value(r.u[0], r.u[2]) >= -1e-9 * scale);
      // Grid points are feasible candidates: the solver's optimum is no worse than the best of
      // them (up to its tolerance), and close to it.
      INFO("trial " << trial << " u " << r.u.transpose() << " nominal " << u_nom.transpose() << " solve "
                    << to_string(r.solve.status) << " code " << r.solve.code << " drift " << cond.drift << " gain "
                    << cond.gain.transpose() << " curvature " << cond.curvature(2, 2));
      // After an SLSQP error the filter re-solves on the grid (grid_on_solver_error, on here);
      // without it (the default), it applies a checked point (the linearised solution or the box
      // maximiser), feasible but not optimal.
      if (r.solve.status == SolverStatus::failed || r.solve.status == SolverStatus::roundoff) {
        ++errors;
        REQUIRE(cost(r.u[0], r.u[2]) <= best + 1e-6);
        CbfSolverParams plain = box_weighted();
        plain.grid_on_solver_error = false;
        BarrierList again;
        again.push_back(std::make_unique<DetOpBarrier>(0.5, 0.0, BarrierSoftness{}));
        CbfFilter second(std::move(again), vehicle, plain);
        const FilterResult s = second.filter(fb, box, u_nom);
        REQUIRE(value(s.u[0], s.u[2]) >= -1e-9 * scale);
      } else {
        REQUIRE(cost(r.u[0], r.u[2]) <= best + 1e-6);
      }
    }
  }
  CHECK(active >= 20);
  INFO("infeasible cases seen: " << infeasible << ", SLSQP errors: " << errors);
}

TEST_CASE("glider det_op through the barrier interface: B = D^2 with its margin", "[glider][barrier]") {
  const GliderParams p;
  test::RandomPoints rng(12);
  const double gamma = 0.5, margin = 1e-4;
  for (int trial = 0; trial < 200; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const Feedback fb = test::glider_feedback(c);
    const BarrierCondition k = det_op(p, fb, gamma, margin), plain = det_op(p, fb, gamma);
    const Eigen::Vector2d vr = (c.state.rotation * c.state.velocity).head<2>() - c.target.velocity;
    const Eigen::Vector3d& pos = c.state.position;
    const double D = (pos.x() - c.target.position.x()) * vr.y() - (pos.y() - c.target.position.y()) * vr.x();
    REQUIRE(plain.value == Approx(D * D).epsilon(1e-9).margin(1e-15));
    REQUIRE(k.value == Approx(plain.value - margin).margin(1e-15));
    REQUIRE_FALSE(k.affine());
    REQUIRE(k.gain[1] == 0.0);
    const Eigen::Vector3d u(rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78));
    // dB/dt + gamma (B - margin): the margin only shifts the class-K term.
    REQUIRE(k.at(u) == Approx(plain.at(u) - gamma * margin).epsilon(1e-12).margin(1e-15));
  }
  // The filter reports its one barrier by name, with value and residual.
  Glider vehicle(p);
  BarrierList list;
  list.push_back(std::make_unique<DetOpBarrier>(gamma, margin, BarrierSoftness{}));
  CbfFilter filter(std::move(list), vehicle, box_weighted());
  CHECK(filter.barrier_names() == std::vector<std::string>{"det_op"});
  const test::RandomGliderCase c = test::random_glider_case(rng);
  const Feedback fb = test::glider_feedback(c);
  const FilterResult r = filter.filter(fb, vehicle.input_box(fb, 0.2), Eigen::Vector3d(0.03, 0.005, 0.1));
  REQUIRE(r.barriers.size() == 1);
  CHECK(r.barriers[0].value == r.barrier);
  CHECK(r.barriers[0].residual == r.residual);
}
