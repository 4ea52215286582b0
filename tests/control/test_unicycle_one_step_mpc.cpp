// The one-step MPC against a dense brute-force search over (u1, u2), with the cost evaluated
// by the independent exact unicycle step (not the MPC's own affine prediction).

#include <catch2/catch.hpp>

#include "obs_track/control/unicycle_one_step_mpc.hpp"
#include "obs_track/vehicles/unicycle.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

double step_cost(const Feedback& fb, const Eigen::Vector2d& u, double dt) {
  const Eigen::Vector4d next = unicycle_step<double>(fb.state.head<4>(), u[0], u[1], dt, 1e9);
  return (next.head<2>() - fb.target.velocity * dt).squaredNorm();
}

}  // namespace

TEST_CASE("one-step MPC finds the optimum of a dense brute-force search", "[mpc]") {
  const double dt = 0.2;
  Unicycle vehicle{UnicycleParams{}};
  UnicycleOneStepMpc mpc(OneStepMpcParams{}, dt);
  test::RandomPoints rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    Feedback fb;
    const double range = trial % 3 == 0 ? rng.uniform(0.01, 0.2) : rng.uniform(0.2, 6.0);
    const double bearing = rng.uniform(-3.14, 3.14);
    fb.state = Eigen::Vector4d(range * std::cos(bearing), range * std::sin(bearing), rng.uniform(-3.14, 3.14),
                               rng.uniform(-0.3, 0.3));
    fb.target.velocity = Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    const InputBox box = vehicle.input_box(fb, dt);

    const OneStepChoice mine = mpc.solve(fb, box);
    REQUIRE((mine.u.array() >= box.lower.array()).all());
    REQUIRE((mine.u.array() <= box.upper.array()).all());
    REQUIRE(mine.cost == Approx(step_cost(fb, mine.u, dt)).epsilon(1e-9).margin(1e-14));

    double brute = std::numeric_limits<double>::infinity();
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector2d u = box.lower + (box.upper - box.lower).cwiseProduct(Eigen::Vector2d(i, j) / n);
        brute = std::min(brute, step_cost(fb, u, dt));
      }
    }
    REQUIRE(mine.cost <= brute + 1e-12);
  }
}

TEST_CASE("one-step MPC drives straight at a target ahead", "[mpc]") {
  // Target 1 m straight ahead, at rest: accelerate fully, no turn.
  Feedback fb;
  fb.state = Eigen::Vector4d(-1.0, 0.0, 0.0, 0.1);
  fb.target.velocity.setZero();
  Unicycle vehicle{UnicycleParams{}};
  UnicycleOneStepMpc mpc(OneStepMpcParams{}, 0.2);
  const Eigen::VectorXd u = mpc.command(fb, vehicle.input_box(fb, 0.2));
  CHECK(u[0] == Approx(0.3));
  CHECK(std::abs(u[1]) < 1e-6);
}
