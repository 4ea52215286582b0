// The glider's observability MPC (paper Eq. 23 on the tail angle): its prediction against the
// plant integrated by CVODE, its finite-difference gradient against an independent one on the
// whole horizon, its solve against its warm start, and its inputs in the box in closed loop.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/vehicles/glider/glider_observability_mpc.hpp"
#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "glider_test_support.hpp"
#include "regression_support.hpp"

using namespace obs_track;
using Index = GliderFeedbackIndex;

namespace {

// The glider's fixed input box (it does not depend on the state).
InputBox glider_box() { return Glider(GliderParams{}).input_box(Feedback{}, 0.2); }

}  // namespace

TEST_CASE("glider MPC prediction agrees with the plant integrated by CVODE", "[glider][observability_mpc]") {
  // beta = 1, N = 1: the cost is dt ||tau_e(t + dt)||^2 of the RK4 prediction, which converges
  // to the plant's as the RK4 step shrinks.
  const GliderParams model;
  ObservabilityMpcParams p;
  p.horizon = 1;
  p.beta = 1.0;
  const double dt = 0.2;
  test::RandomPoints rng(41);
  for (int trial = 0; trial < 20; ++trial) {
    const test::RandomGliderCase c = test::random_glider_case(rng);
    const GliderInput u{rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78)};
    const double predicted = glider_observability_mpc_cost(model, p, test::glider_feedback(c), dt, u.m0, u.rp1, {u.delta}, nullptr);
    ObservabilityMpcParams fine = p;
    fine.prediction_step = 0.01;
    const double predicted_fine =
        glider_observability_mpc_cost(model, fine, test::glider_feedback(c), dt, u.m0, u.rp1, {u.delta}, nullptr);

    Glider glider(model);
    auto plant = glider.make_plant();
    Eigen::VectorXd x(kGliderStateSize);
    pack_glider_state(c.state, x.data());
    plant->hold(Eigen::Vector3d(u.m0, u.rp1, u.delta));
    CvodeIntegrator integrator(*plant, IntegratorParams{});
    integrator.advance(0.0, dt, x);
    const Eigen::Vector2d rel = x.head<2>() - dt * c.target.velocity;
    // RK4 is 4th order: 1e-6 relative at the default 0.05 s step, 1e-9 at 0.01 s (CVODE at
    // rtol 1e-9 is the reference).
    REQUIRE(predicted == Approx(dt * rel.squaredNorm()).epsilon(1e-6).margin(1e-10));
    REQUIRE(predicted_fine == Approx(dt * rel.squaredNorm()).epsilon(1e-9).margin(1e-12));
  }
}

TEST_CASE("glider MPC gradient matches central differences of the whole horizon", "[glider][observability_mpc]") {
  const GliderParams model;
  test::RandomPoints rng(42);
  for (const ObservabilityMetric metric : {ObservabilityMetric::barrier, ObservabilityMetric::inverse_condition}) {
    ObservabilityMpcParams p;
    p.metric = metric;
    for (int trial = 0; trial < 10; ++trial) {
      const Feedback fb = test::glider_feedback(test::random_glider_case(rng));
      std::vector<double> d(static_cast<std::size_t>(p.horizon));
      for (double& x : d) x = rng.uniform(-0.7, 0.7);
      std::vector<double> g;
      const double f = glider_observability_mpc_cost(model, p, fb, 0.2, 0.03, 0.005, d, &g);
      REQUIRE(f == glider_observability_mpc_cost(model, p, fb, 0.2, 0.03, 0.005, d, nullptr));
      for (std::size_t k = 0; k < d.size(); ++k) {
        std::vector<double> up = d, down = d;
        up[k] += 1e-4;
        down[k] -= 1e-4;
        const double fd = (glider_observability_mpc_cost(model, p, fb, 0.2, 0.03, 0.005, up, nullptr) -
                           glider_observability_mpc_cost(model, p, fb, 0.2, 0.03, 0.005, down, nullptr)) / 2e-4;
        REQUIRE(g[k] == Approx(fd).epsilon(1e-3).margin(1e-7));
      }
    }
  }
}

TEST_CASE("glider MPC never ends worse than its warm start, inside the box", "[glider][observability_mpc]") {
  const GliderParams model;
  const ObservabilityMpcParams p;
  const InputBox box = glider_box();
  test::RandomPoints rng(43);
  for (int trial = 0; trial < 10; ++trial) {
    const Feedback fb = test::glider_feedback(test::random_glider_case(rng));
    GliderObservabilityMpc mpc(model, BacksteppingParams{}, p, 0.2, fb.state[Index::depth]);
    const Eigen::VectorXd u = mpc.command(fb, box);
    REQUIRE((u.array() >= box.lower.array()).all());
    REQUIRE((u.array() <= box.upper.array()).all());
    REQUIRE(mpc.last_solve().status != SolverStatus::failed);
    // The warm start of a first call is the backstepping's tail angle over the whole horizon.
    GliderBackstepping backstepping(model, BacksteppingParams{}, 0.2, fb.state[Index::depth]);
    const Eigen::VectorXd b = backstepping.command(fb, box);
    const std::vector<double> start(static_cast<std::size_t>(p.horizon), b[2]);
    CHECK(glider_observability_mpc_cost(model, p, fb, 0.2, b[0], b[1], mpc.plan(), nullptr) <=
          glider_observability_mpc_cost(model, p, fb, 0.2, b[0], b[1], start, nullptr) + 1e-12);
  }
}

TEST_CASE("glider MPC closed loop: inputs in the box at every step, every solve recorded", "[glider][observability_mpc]") {
  Scenario sc = io::load_scenario(test::source_path("scenarios/paper/table3/glider_optimize.yaml"));
  sc.simulation.duration = 30.0;
  const RunRecord r = run_closed_loop(sc);
  const InputBox box = glider_box();
  for (const SampleRecord& s : r.samples) {
    REQUIRE((s.u.array() >= box.lower.array()).all());
    REQUIRE((s.u.array() <= box.upper.array()).all());
    REQUIRE(s.nominal_solve.status != SolverStatus::none);
    REQUIRE(s.nominal_solve.status != SolverStatus::failed);
  }
}
