// The one-step MPC against a dense brute-force search over (u1, u2), with the cost evaluated
// by the independent exact unicycle step (not the MPC's own affine prediction).

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

#include "obs_track/control/one_step_mpc.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

namespace {

double step_cost(const Feedback& fb, const Eigen::Vector2d& u, double dt) {
  const Eigen::Vector4d next = unicycle_step<double>(fb.state.head<4>(), u[0], u[1], dt, 1e9);
  return (next.head<2>() - fb.target.velocity * dt).squaredNorm();
}

}  // namespace

TEST_CASE("one-step MPC finds the optimum of a dense brute-force search", "[mpc]") {
  const double dt = 0.2;
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  OneStepMpcParams params;
  params.turn_rate_search = GENERATE(TurnRateSearch::golden_section, TurnRateSearch::brent);
  INFO("search " << to_string(params.turn_rate_search));
  OneStepMpc mpc(params, dt);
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
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  OneStepMpc mpc(OneStepMpcParams{}, 0.2);
  const Eigen::VectorXd u = mpc.command(fb, vehicle.input_box(fb, 0.2));
  CHECK(u[0] == Approx(0.3));
  CHECK(std::abs(u[1]) < 1e-6);
}

namespace {

// The search as it was before its speed-up: every grid point in turn, each cost through
// predict_one_step and best_acceleration. The solver must choose the same input to the bit.
OneStepChoice reference_solve(const OneStepMpcParams& params, double dt, const Feedback& fb, const InputBox& box) {
  const Eigen::Vector2d r0 = fb.state.head<2>();
  const double psi = fb.state[2], v = fb.state[3];
  const double lo = box.lower[0], hi = box.upper[0];
  auto at = [&](double w) { return best_acceleration(predict_one_step(r0, psi, v, w, dt, fb.target.velocity), w, lo, hi); };
  const int n = std::max(3, params.turn_rate_grid);
  const double wlo = box.lower[1], whi = box.upper[1];
  const double step = (whi - wlo) / (n - 1);
  int best = 0;
  OneStepChoice best_choice = at(wlo);
  for (int i = 1; i < n; ++i) {
    OneStepChoice c = at(wlo + i * step);
    if (c.cost < best_choice.cost) {
      best = i;
      best_choice = c;
    }
  }
  double a = wlo + std::max(0, best - 1) * step;
  double b = wlo + std::min(n - 1, best + 1) * step;
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  OneStepChoice c1 = at(x1), c2 = at(x2);
  const double resolution = 8.0 * std::numeric_limits<double>::epsilon() * std::max({std::abs(a), std::abs(b), 1e-300});
  const double tolerance = std::max(params.turn_rate_tolerance, resolution);
  for (int iteration = 0; b - a > tolerance && iteration < 2000; ++iteration) {
    if (c1.cost <= c2.cost) {
      b = x2;
      x2 = x1;
      c2 = c1;
      x1 = b - kInvPhi * (b - a);
      c1 = at(x1);
    } else {
      a = x1;
      x1 = x2;
      c1 = c2;
      x2 = a + kInvPhi * (b - a);
      c2 = at(x2);
    }
  }
  for (const OneStepChoice& c : {c1, c2})
    if (c.cost < best_choice.cost) best_choice = c;
  return best_choice;
}

// A state for the search tests: on the target (every 7th) or 1e-4 to 10 m from it, any
// heading, the speed 0, at either bound or random, the target at rest (every 11th) or moving.
Feedback random_search_case(test::RandomPoints& rng, int trial) {
  Feedback fb;
  const double range = trial % 7 == 0 ? 0.0 : std::pow(10.0, rng.uniform(-4, 1));
  const double bearing = rng.uniform(-3.14, 3.14);
  const double speeds[] = {0.0, 0.3, -0.3, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
  const double heading = rng.uniform(-40, 40);
  fb.state = Eigen::Vector4d(range * std::cos(bearing), range * std::sin(bearing), heading, speeds[trial % 5]);
  fb.target.velocity = trial % 11 == 0 ? Eigen::Vector2d::Zero()
                                       : Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
  return fb;
}

}  // namespace

TEST_CASE("one-step MPC: the faster search chooses the former search's input to the bit", "[mpc]") {
  // Random states near and far from the target (down to on it), every speed including 0 and the
  // bound, saturated acceleration boxes, several grids (the coarse-first search, and the plain
  // loop beyond its largest grid) and dt: the same u and cost, bit for bit.
  test::RandomPoints rng(15);
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  int differing_turns = 0;
  for (int trial = 0; trial < 12000; ++trial) {
    OneStepMpcParams params;
    params.turn_rate_search = TurnRateSearch::golden_section;  // the former search is golden-section's
    const int grids[] = {3, 4, 5, 41, 41, 41, 100, 600};
    params.turn_rate_grid = grids[trial % 8];
    const double dt = trial % 5 == 0 ? 0.05 : 0.2;
    const Feedback fb = random_search_case(rng, trial);
    const InputBox box = vehicle.input_box(fb, dt);
    OneStepMpc mpc(params, dt);
    const OneStepChoice got = mpc.solve(fb, box);
    const OneStepChoice want = reference_solve(params, dt, fb, box);
    INFO("trial " << trial);
    REQUIRE(got.u[0] == want.u[0]);
    REQUIRE(got.u[1] == want.u[1]);
    REQUIRE(got.cost == want.cost);
    differing_turns += want.u[1] != 0.0 ? 1 : 0;
  }
  CHECK(differing_turns > 6000);
}

TEST_CASE("one-step MPC: Brent's refinement reaches the golden-section search's cost", "[mpc]") {
  // The two refinements of the same grid bracket, to the same width: on random states (on the
  // target to 10 m, every speed, both dt, several grids) Brent's least cost is the golden
  // section's to the rounding of the costs, and its turn rate lies within the bracket width of
  // the golden section's wherever the minimum is a sharp one.
  test::RandomPoints rng(16);
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  int close_turns = 0, strictly_better = 0, worse_than_rounding = 0;
  for (int trial = 0; trial < 12000; ++trial) {
    OneStepMpcParams golden;
    golden.turn_rate_search = TurnRateSearch::golden_section;  // not the default since brent is
    const int grids[] = {3, 5, 41, 41, 41, 100};
    golden.turn_rate_grid = grids[trial % 6];
    OneStepMpcParams brent = golden;
    brent.turn_rate_search = TurnRateSearch::brent;
    const double dt = trial % 5 == 0 ? 0.05 : 0.2;
    const Feedback fb = random_search_case(rng, trial);
    const InputBox box = vehicle.input_box(fb, dt);
    const OneStepChoice g = OneStepMpc(golden, dt).solve(fb, box);
    const OneStepChoice b = OneStepMpc(brent, dt).solve(fb, box);
    INFO("trial " << trial << " golden " << g.cost << " at " << g.u[1] << ", brent " << b.cost << " at " << b.u[1]
                  << ", difference " << b.cost - g.cost << ", range " << fb.state.head<2>().norm() << ", speed "
                  << fb.state[3]);
    REQUIRE((b.u.array() >= box.lower.array()).all());
    REQUIRE((b.u.array() <= box.upper.array()).all());
    // Equal to nine digits everywhere; beyond the costs' rounding only where the cost hardly
    // depends on the turn rate (at rest beside the target, where a wiggle of 1e-13 in a flat
    // cost can hold one search's point and not the other's).
    REQUIRE(b.cost <= g.cost * (1.0 + 1e-9) + 1e-15);
    strictly_better += b.cost < g.cost ? 1 : 0;
    worse_than_rounding += b.cost > g.cost * (1.0 + 1e-13) + 1e-18 ? 1 : 0;
    close_turns += std::abs(b.u[1] - g.u[1]) <= 1e-8 ? 1 : 0;
  }
  CHECK(close_turns > 11000);
  CHECK(strictly_better > 0);
  CHECK(worse_than_rounding < 60);  // of 12,000
  WARN("Brent below the golden section on " << strictly_better << ", above it beyond rounding on "
                                            << worse_than_rounding << " of 12000 states");
}
