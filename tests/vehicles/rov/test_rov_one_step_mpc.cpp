// The ROV's one-step MPC (vehicles/rov/rov_one_step_mpc.hpp): the box least squares against a
// dense search, the horizontal command against a dense search of the predicted cost on the
// plant's exact step, the heading and depth channels, and the closed loop tracking a figure-8.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/vehicles/rov/rov.hpp"
#include "obs_track/vehicles/rov/rov_one_step_mpc.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("ROV box least squares: no point of a dense grid of the box does better", "[rov][mpc]") {
  test::RandomPoints rng(31);
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::Matrix2d A;
    A << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
    if (trial % 10 == 0) A.col(1) = 0.5 * A.col(0);  // singular
    const Eigen::Vector2d b(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Eigen::Vector2d lo(-1.0, -0.5), hi(1.0, 0.5);
    const Eigen::Vector2d c = rov_box_least_squares(A, b, lo, hi);
    REQUIRE((c.array() >= lo.array()).all());
    REQUIRE((c.array() <= hi.array()).all());
    const double best = (A * c + b).squaredNorm();
    double grid = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j) {
        const Eigen::Vector2d g(lo[0] + (hi[0] - lo[0]) * i / 200.0, lo[1] + (hi[1] - lo[1]) * j / 200.0);
        grid = std::min(grid, (A * g + b).squaredNorm());
      }
    INFO("trial " << trial);
    CHECK(best <= grid + 1e-12);
  }
}

TEST_CASE("ROV one-step MPC: the horizontal command minimises the predicted error on the exact step", "[rov][mpc]") {
  const RovParams params;
  Rov rov(params);
  const double dt = 0.2;
  RovOneStepMpc mpc(params, RovTrackParams{}, 0.3, dt);
  test::RandomPoints rng(32);
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::Matrix<double, 8, 1> x;
    x << rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.5, 3), rng.uniform(-3, 3), rng.uniform(-1, 1),
        rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-1, 1);
    TargetState tg{Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                   Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)), 0.0};
    Feedback fb;
    fb.target = tg;
    fb.state = rov.feedback_state(rov.relative(x, tg).position, rov.measure(x, tg));
    const InputBox box = rov.input_box(fb, dt);
    const Eigen::VectorXd u = mpc.command(fb, box);
    REQUIRE(u.size() == 4);
    REQUIRE((u.array() >= box.lower.array()).all());
    REQUIRE((u.array() <= box.upper.array()).all());
    const Eigen::Vector2d target_next = tg.velocity * dt + 0.5 * dt * dt * tg.acceleration;
    auto predicted_cost = [&](double uc, double vc) {
      const Eigen::Matrix<double, 8, 1> next = rov_step(params, x, Eigen::Vector4d(uc, vc, u[2], u[3]), dt);
      return (next.head<2>() - target_next).squaredNorm();
    };
    const double chosen = predicted_cost(u[0], u[1]);
    double grid = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 100; ++j)
        grid = std::min(grid, predicted_cost(-params.surge_max + 2 * params.surge_max * i / 100.0,
                                             -params.sway_max + 2 * params.sway_max * j / 100.0));
    INFO("trial " << trial << " chosen " << chosen << " grid " << grid);
    CHECK(chosen <= grid + 1e-12);
    // Heading held at 0.3 rad, depth 1 m below the target: the channels' first-order commands.
    CHECK(u[3] == rov_channel_command(std::remainder(0.3 - x[3], 2 * M_PI), dt, 2.0, -1.0, 1.0));
    CHECK(u[2] == rov_channel_command(1.0 - x[2], dt, 5.0, box.lower[2], box.upper[2]));
  }
}

TEST_CASE("ROV one-step MPC tracks a figure-8 target at its depth offset", "[rov][mpc]") {
  // State feedback on the exact plant: from 3.2 m off and 1.5 m too deep, the horizontal error
  // is below 2 cm, the depth within 1 cm of the reference and the heading within 1e-3 rad of
  // the held one over the last 100 s of 150 s.
  const double dt = 0.2;
  const RovParams params;
  Rov rov(params);
  const RovTrackParams track;
  RovOneStepMpc mpc(params, track, 0.5, dt);
  const FigureEight target(7.0, 3.0, 250.0, Eigen::Vector2d::Zero(), 0.5);
  TargetState tg = target.at(0.0);
  Eigen::Matrix<double, 8, 1> x;
  x << tg.position.x() + 3.0, tg.position.y() + 1.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  double worst_horizontal = 0.0, worst_depth = 0.0, worst_heading = 0.0;
  for (int k = 0; k <= 750; ++k) {
    const double t = k * dt;
    tg = target.at(t);
    Feedback fb;
    fb.t = t;
    fb.target = tg;
    fb.state = rov.feedback_state(x.head<2>() - tg.position, rov.measure(x, tg));
    if (t >= 50.0) {
      worst_horizontal = std::max(worst_horizontal, (x.head<2>() - tg.position).norm());
      worst_depth = std::max(worst_depth, std::abs(x[2] - (tg.depth + track.depth_offset)));
      worst_heading = std::max(worst_heading, std::abs(x[3] - 0.5));
    }
    const Eigen::VectorXd u = mpc.command(fb, rov.input_box(fb, dt));
    x = rov_step(params, x, u, dt);
  }
  INFO("worst horizontal error " << worst_horizontal << " m, depth " << worst_depth << " m, heading "
                                 << worst_heading << " rad");
  CHECK(worst_horizontal < 0.02);
  CHECK(worst_depth < 0.01);
  CHECK(worst_heading < 1e-3);
}
