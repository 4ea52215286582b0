// The AUV's one-step MPC with depth (vehicles/auv/auv_one_step_mpc.hpp): the horizontal inputs
// are the unicycle's one-step MPC's, the heave rate is the depth channel's clamped minimiser, and
// in closed loop it tracks a figure-8 target at its depth offset.

#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/vehicles/auv/auv.hpp"
#include "obs_track/vehicles/auv/auv_one_step_mpc.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("AUV depth channel: the clamped minimiser of its one-step cost", "[auv][mpc]") {
  const double dt = 0.2, T = 5.0;
  test::RandomPoints rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    const double z = rng.uniform(0.0, 6.0), z_ref = rng.uniform(0.0, 6.0);
    const double lo = -0.3, hi = 0.3;
    const double w = auv_heave_rate(z, z_ref, dt, T, lo, hi);
    REQUIRE(w >= lo);
    REQUIRE(w <= hi);
    // Against a dense search of (z + w dt - z_aim)^2 over the row.
    const double aim = z_ref + (z - z_ref) * std::exp(-dt / T);
    auto cost = [&](double c) { return (z + c * dt - aim) * (z + c * dt - aim); };
    double best = cost(lo);
    for (int i = 1; i <= 6000; ++i) best = std::min(best, cost(lo + (hi - lo) * i / 6000.0));
    REQUIRE(cost(w) <= best + 1e-15);
  }
  // The reference: the target's depth plus the offset, never above the surface.
  AuvDepthParams p;
  p.depth_offset = 1.0;
  CHECK(auv_depth_reference(2.0, p) == 3.0);
  p.depth_offset = -1.5;
  CHECK(auv_depth_reference(1.0, p) == 0.0);
}

TEST_CASE("AUV one-step MPC: horizontal inputs are the unicycle's, the heave rate the depth channel's", "[auv][mpc]") {
  const double dt = 0.2;
  Auv auv{AuvParams{}};
  const AuvDepthParams depth;
  AuvOneStepMpc mpc(OneStepMpcParams{}, depth, dt);
  OneStepMpc planar(OneStepMpcParams{}, dt);
  test::RandomPoints rng(22);
  for (int trial = 0; trial < 30; ++trial) {
    Feedback fb;
    fb.state.resize(5);
    fb.state << rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0), rng.uniform(-3.1, 3.1), rng.uniform(-0.5, 0.5),
        rng.uniform(0.0, 5.0);
    fb.target.velocity = Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    fb.target.depth = rng.uniform(0.0, 3.0);
    const InputBox box = auv.input_box(fb, dt);
    const Eigen::VectorXd u = mpc.command(fb, box);
    REQUIRE(u.size() == 3);
    REQUIRE((u.array() >= box.lower.array()).all());
    REQUIRE((u.array() <= box.upper.array()).all());
    const OneStepChoice h = planar.solve(fb, box);
    REQUIRE(u[0] == h.u[0]);
    REQUIRE(u[1] == h.u[1]);
    REQUIRE(u[2] == auv_heave_rate(fb.state[4], auv_depth_reference(fb.target.depth, depth), dt,
                                   depth.depth_time_constant, box.lower[2], box.upper[2]));
  }
}

TEST_CASE("AUV one-step MPC tracks a figure-8 target at its depth offset", "[auv][mpc]") {
  // State feedback on the exact plant: from 3.2 m off and 1 m too deep, the horizontal error is
  // below 1 cm and the depth within 1 mm of the reference over the last 100 s of 150 s.
  const double dt = 0.2;
  const AuvParams params;
  Auv auv(params);
  AuvDepthParams depth;  // 1 m below the target, time constant 5 s
  AuvOneStepMpc mpc(OneStepMpcParams{}, depth, dt);
  const FigureEight target(7.0, 3.0, 250.0, Eigen::Vector2d::Zero(), 0.5);
  TargetState tg = target.at(0.0);
  Eigen::Matrix<double, 5, 1> x;
  x << tg.position.x() + 3.0, tg.position.y() + 1.0, 2.5, 0.0, 0.0;
  double worst_horizontal = 0.0, worst_depth = 0.0;
  for (int k = 0; k <= 750; ++k) {
    const double t = k * dt;
    tg = target.at(t);
    Feedback fb;
    fb.t = t;
    fb.target = tg;
    fb.state = auv.feedback_state(x.head<2>() - tg.position, auv.measure(x, tg));
    if (t >= 50.0) {
      worst_horizontal = std::max(worst_horizontal, (x.head<2>() - tg.position).norm());
      worst_depth = std::max(worst_depth, std::abs(x[2] - (tg.depth + depth.depth_offset)));
    }
    const Eigen::VectorXd u = mpc.command(fb, auv.input_box(fb, dt));
    x = auv_step<double>(x, u[0], u[1], u[2], dt, params.speed_max);
  }
  INFO("worst horizontal error " << worst_horizontal << " m, worst depth error " << worst_depth << " m");
  CHECK(worst_horizontal < 0.01);
  CHECK(worst_depth < 1e-3);
}
