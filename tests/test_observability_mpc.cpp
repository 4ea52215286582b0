// The observability-optimising MPC (paper Eq. 23): its AutoDiff gradient, its constraints,
// and, with beta = 1 and a one-step horizon, agreement with the one-step MPC it then equals.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/control/unicycle_observability_mpc.hpp"
#include "obs_track/control/unicycle_one_step_mpc.hpp"
#include "obs_track/vehicles/unicycle.hpp"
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

}  // namespace

TEST_CASE("observability MPC gradient matches central differences", "[mpc][observability_mpc]") {
  test::RandomPoints rng(31);
  ObservabilityMpcParams p;
  for (int trial = 0; trial < 50; ++trial) {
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
      REQUIRE(g[i] == Approx(fd).epsilon(1e-5).margin(1e-8));
    }
  }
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
  test::RandomPoints rng(33);
  Unicycle vehicle{UnicycleParams{}};
  ObservabilityMpcParams p;
  p.horizon = 1;
  p.beta = 1.0;
  p.tolerance = 1e-12;
  UnicycleOneStepMpc one_step(OneStepMpcParams{}, 0.2);
  int equal = 0;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    const Feedback fb = random_feedback(rng);
    const InputBox box = vehicle.input_box(fb, 0.2);
    UnicycleObservabilityMpc mpc(p, UnicycleParams{}, 0.2);
    const Eigen::VectorXd u = mpc.command(fb, box);
    const double mine = observability_mpc_cost(p, fb, 0.2, {u[0], u[1]}, nullptr);
    const double best = 0.2 * one_step.solve(fb, box).cost;
    REQUIRE(mine >= best - 1e-12);  // never below the global optimum
    equal += mine <= best * (1.0 + 1e-6) + 1e-12;
  }
  // SLSQP is a local method started from zero input: it finds the global optimum on most states.
  CHECK(equal >= trials * 8 / 10);
}
