// The observability-optimising MPC (paper Eq. 23): its AutoDiff gradient, its constraints,
// and, with beta = 1 and a one-step horizon, agreement with the one-step MPC it then equals.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/vehicles/unicycle/unicycle_observability_mpc.hpp"
#include "obs_track/control/one_step_mpc.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"
#include "regression_support.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

Feedback random_feedback(test::RandomPoints& rng) {
  Feedback fb;
  const double range = rng.uniform(0.3, 5.0), bearing = rng.uniform(-3.14, 3.14);
  fb.state = Eigen::Vector4d(range * std::cos(bearing), range * std::sin(bearing), rng.uniform(-3.14, 3.14),
                             rng.uniform(-0.3, 0.3));
  fb.target.velocity = Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
  return fb;
}

// The AutoDiff gradient of the horizon cost against central differences at random inputs.
void check_gradient(const ObservabilityMpcParams& p, test::RandomPoints& rng, int trials, double rel, double abs) {
  for (int trial = 0; trial < trials; ++trial) {
    const Feedback fb = random_feedback(rng);
    std::vector<double> z(static_cast<std::size_t>(2 * p.horizon));
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = i % 2 ? rng.uniform(-0.78, 0.78) : rng.uniform(-0.3, 0.3);
    std::vector<double> g;
    const double f = observability_mpc_cost(p, fb, 0.2, z, &g);
    REQUIRE(f == Approx(observability_mpc_cost(p, fb, 0.2, z, nullptr)).epsilon(1e-14));
    for (std::size_t i = 0; i < z.size(); ++i) {
      std::vector<double> zp = z, zm = z;
      zp[i] += 1e-6;
      zm[i] -= 1e-6;
      const double fd = (observability_mpc_cost(p, fb, 0.2, zp, nullptr) - observability_mpc_cost(p, fb, 0.2, zm, nullptr)) / 2e-6;
      REQUIRE(g[i] == Approx(fd).epsilon(rel).margin(abs));
    }
  }
}

}  // namespace

TEST_CASE("observability MPC gradient matches central differences", "[mpc][observability_mpc]") {
  test::RandomPoints rng(31);
  check_gradient(ObservabilityMpcParams{}, rng, 50, 1e-5, 1e-8);
}

TEST_CASE("observability MPC keeps every predicted speed in bounds", "[mpc][observability_mpc]") {
  test::RandomPoints rng(32);
  Unicycle vehicle{UnicycleParams{}};
  for (int trial = 0; trial < 30; ++trial) {
    Feedback fb = random_feedback(rng);
    fb.state[3] = trial % 2 ? 0.29 : -0.29;  // near the bound: the speed rows matter
    UnicycleObservabilityMpc mpc(ObservabilityMpcParams{}, UnicycleParams{}, 0.2);
    const InputBox box = vehicle.input_box(fb, 0.2);
    const Eigen::VectorXd u = mpc.command(fb, box);
    REQUIRE((u.array() >= box.lower.array()).all());
    REQUIRE((u.array() <= box.upper.array()).all());
    double v = fb.state[3];
    for (std::size_t j = 0; 2 * j < mpc.plan().size(); ++j) {
      v += 0.2 * mpc.plan()[2 * j];
      REQUIRE(std::abs(v) <= 0.3 + 1e-7);
    }
  }
}

TEST_CASE("with beta = 1 and one step the observability MPC is the one-step MPC", "[mpc][observability_mpc]") {
  // Cost dt ||tau_e(t + dt)||^2: the one-step MPC's, which that controller minimises globally.
  // Started from the one-step MPC's answer, SLSQP must stay there ("started from the
  // one-step nominal controller's answer, the MPC returns the same input").
  test::RandomPoints rng(33);
  Unicycle vehicle{UnicycleParams{}};
  ObservabilityMpcParams p;
  p.horizon = 1;
  p.beta = 1.0;
  p.tolerance = 1e-12;
  // The golden-section search, whose point is within its 1e-9 rad/s bracket of the minimum;
  // Brent's (the default) reaches the same cost but, on a flat minimum, a turn rate 6.7e-6
  // rad/s away (trial 115, the only one of 200), beyond this test's 1e-6.
  OneStepMpcParams search;
  search.turn_rate_search = TurnRateSearch::golden_section;
  OneStepMpc one_step(search, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    INFO("trial " << trial);
    const Feedback fb = random_feedback(rng);
    const InputBox box = vehicle.input_box(fb, 0.2);
    const auto best = one_step.solve(fb, box);
    UnicycleObservabilityMpc mpc(p, UnicycleParams{}, 0.2);
    mpc.warm_start({best.u[0], best.u[1]});
    const Eigen::VectorXd u = mpc.command(fb, box);
    const double mine = observability_mpc_cost(p, fb, 0.2, {u[0], u[1]}, nullptr);
    REQUIRE(mine >= 0.2 * best.cost - 1e-12);  // never below the global optimum
    REQUIRE(mine <= 0.2 * best.cost * (1.0 + 1e-9) + 1e-14);
    // The same input, within the solvers' tolerances (the turn rate's golden-section bracket
    // is 1e-9 rad/s; SLSQP's xtol 1e-12 relative), where the optimum is strict.
    CHECK(u[0] == Approx(best.u[0]).margin(1e-6));
    CHECK(u[1] == Approx(best.u[1]).margin(1e-6));
    CHECK(mpc.last_solve().status != SolverStatus::failed);
  }
}

TEST_CASE("observability MPC with the inverse condition metric: gradient and a solve", "[mpc][observability_mpc]") {
  test::RandomPoints rng(34);
  ObservabilityMpcParams p;
  p.metric = ObservabilityMetric::inverse_condition;
  check_gradient(p, rng, 50, 1e-4, 1e-7);
  // beta = 0: the solve raises sigma_min / sigma_max of the predicted O_p above the warm start's.
  p.beta = 0.0;
  Unicycle vehicle{UnicycleParams{}};
  for (int trial = 0; trial < 20; ++trial) {
    const Feedback fb = random_feedback(rng);
    UnicycleObservabilityMpc mpc(p, UnicycleParams{}, 0.2);
    mpc.command(fb, vehicle.input_box(fb, 0.2));
    const std::vector<double> zero(static_cast<std::size_t>(2 * p.horizon), 0.0);
    CHECK(observability_mpc_cost(p, fb, 0.2, mpc.plan(), nullptr) <= observability_mpc_cost(p, fb, 0.2, zero, nullptr) + 1e-12);
  }
}

TEST_CASE("observability MPC closed loop: box and speed bounds at every step, solver status recorded",
          "[mpc][observability_mpc]") {
  Scenario sc = io::load_scenario(test::source_path("scenarios/paper/table3/unicycle_optimize.yaml"));
  sc.simulation.duration = 60.0;
  const RunRecord r = run_closed_loop(sc);
  const UnicycleParams limits;
  int solved = 0;
  for (const SampleRecord& s : r.samples) {
    REQUIRE(std::abs(s.u[0]) <= limits.accel_max + 1e-12);
    REQUIRE(std::abs(s.u[1]) <= limits.turn_rate_max + 1e-12);
    REQUIRE(std::abs(s.true_state[3]) <= limits.speed_max + 1e-9);
    REQUIRE(s.nominal_solve.status != SolverStatus::none);
    REQUIRE(s.nominal_solve.evaluations >= 1);
    solved += s.nominal_solve.status != SolverStatus::failed;
  }
  CHECK(solved == static_cast<int>(r.samples.size()));
}
