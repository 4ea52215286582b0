// The 3D kinematic AUV (vehicles/auv/): its dynamics against finite differences of its exact
// step and against CVODE, its relative motion against finite differences of the plant's motion,
// its measurements and its input box.

#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/vehicles/auv/auv.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

namespace {

Eigen::VectorXd rhs_of(Plant& plant, const Eigen::VectorXd& x) {
  Eigen::VectorXd xdot(5);
  plant.rhs(0.0, x.data(), xdot.data());
  return xdot;
}

// A random state well inside the speed bound, and a random input in the box.
Eigen::Matrix<double, 5, 1> random_state(test::RandomPoints& rng, double vmax) {
  Eigen::Matrix<double, 5, 1> s;
  s << rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(0.5, 4.0), rng.uniform(-3.1, 3.1),
      rng.uniform(-0.8 * vmax, 0.8 * vmax);
  return s;
}

Eigen::Vector3d random_input(test::RandomPoints& rng, const AuvParams& p) {
  return Eigen::Vector3d(rng.uniform(-p.accel_max, p.accel_max), rng.uniform(-p.turn_rate_max, p.turn_rate_max),
                         rng.uniform(-p.heave_rate_max, p.heave_rate_max));
}

}  // namespace

TEST_CASE("AUV plant: the right-hand side is the derivative of the exact step", "[auv]") {
  const AuvParams p;
  Auv auv(p);
  std::unique_ptr<Plant> plant = auv.make_plant();
  test::RandomPoints rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Matrix<double, 5, 1> s = random_state(rng, p.speed_max);
    const Eigen::Vector3d u = random_input(rng, p);
    plant->hold(u);
    Eigen::VectorXd x = s;
    plant->begin_segment(0.0, x.data());
    // Second-order one-sided difference of the exact step: (4 s(h) - s(2h) - 3 s(0)) / (2 h).
    const double h = 1e-4;
    const Eigen::Matrix<double, 5, 1> s1 = auv_step<double>(s, u[0], u[1], u[2], h, p.speed_max);
    const Eigen::Matrix<double, 5, 1> s2 = auv_step<double>(s, u[0], u[1], u[2], 2.0 * h, p.speed_max);
    const Eigen::VectorXd fd = (4.0 * s1 - s2 - 3.0 * s) / (2.0 * h);
    REQUIRE((fd - rhs_of(*plant, x)).norm() < 1e-7);
  }
}

TEST_CASE("AUV plant integrated by CVODE over a sample is the exact step, speed saturating", "[auv]") {
  const AuvParams p;
  Auv auv(p);
  std::unique_ptr<Plant> plant = auv.make_plant();
  CvodeIntegrator integrator(*plant, IntegratorParams{});
  test::RandomPoints rng(12);
  int saturated = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::Matrix<double, 5, 1> s = random_state(rng, p.speed_max);
    // Every third start is near the bound with full acceleration toward it: the event fires.
    Eigen::Vector3d u = random_input(rng, p);
    if (trial % 3 == 0) {
      s[4] = (trial % 2 == 0 ? 1.0 : -1.0) * (p.speed_max - 0.02);
      u[0] = (trial % 2 == 0 ? 1.0 : -1.0) * p.accel_max;
      ++saturated;
    }
    plant->hold(u);
    Eigen::VectorXd x = s;
    integrator.advance(0.0, 0.2, x);
    const Eigen::Matrix<double, 5, 1> exact = auv_step<double>(s, u[0], u[1], u[2], 0.2, p.speed_max);
    REQUIRE((x - exact).norm() < 1e-7);
    REQUIRE(std::abs(x[4]) <= p.speed_max);
  }
  CHECK(saturated == 10);
}

TEST_CASE("AUV relative motion: velocity and acceleration against finite differences of the plant's motion", "[auv]") {
  // The relative position p(t) = [x - x_ta, y - y_ta, z - z_ta] along the plant's exact motion
  // under the held input (no speed bound within +-h) and the target's figure-8: its central
  // differences are v_r(u) and a_r(u) of relative_motion().
  const AuvParams p;
  Auv auv(p);
  const FigureEight target(7.0, 3.0, 250.0, Eigen::Vector2d(0.5, -1.0), 1.5);
  test::RandomPoints rng(13);
  for (int trial = 0; trial < 40; ++trial) {
    const double t0 = rng.uniform(0.0, 250.0);
    const Eigen::Matrix<double, 5, 1> s = random_state(rng, p.speed_max);
    const Eigen::Vector3d u = random_input(rng, p);
    auto relative_at = [&](double h) {
      const Eigen::Matrix<double, 5, 1> x = auv_step<double>(s, u[0], u[1], u[2], h, 1e9);
      const TargetState tg = target.at(t0 + h);
      return Eigen::Vector3d(x[0] - tg.position.x(), x[1] - tg.position.y(), x[2] - tg.depth);
    };
    const TargetState tg = target.at(t0);
    Feedback fb;
    fb.t = t0;
    fb.target = tg;
    fb.state = auv.feedback_state(s.head<2>() - tg.position, auv.measure(s, tg));
    const RelativeMotion m = auv.relative_motion(fb);

    const double h = 1e-3;
    const Eigen::Vector3d p0 = relative_at(0.0), pp = relative_at(h), pm = relative_at(-h);
    REQUIRE((m.position - p0).norm() < 1e-12);
    REQUIRE((m.velocity_at(u) - (pp - pm) / (2.0 * h)).norm() < 1e-7);
    REQUIRE((m.acceleration_at(u) - (pp - 2.0 * p0 + pm) / (h * h)).norm() < 1e-5);
    // The gains are the input's exact parts: the relative motion at u = 0 is the drift.
    REQUIRE(m.velocity_gain.rows() == 3);
    REQUIRE(m.velocity_gain.cols() == 3);
    REQUIRE(m.acceleration_gain.cols() == 3);
    for (const Eigen::MatrixXd& c : m.acceleration_curvature) REQUIRE(c.size() == 0);
  }
}

TEST_CASE("AUV measures the 3D range, its depth, heading and speed", "[auv]") {
  Auv auv{AuvParams{}};
  TargetState tg{Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.5};
  Eigen::VectorXd x(5);
  x << 4.0, 6.0, 12.5, 0.3, 0.2;  // 3, 4, 12 from the target: range 13
  const Eigen::VectorXd y = auv.measure(x, tg);
  REQUIRE(y.size() == 4);
  CHECK(y[0] == Approx(13.0));
  CHECK(y[1] == 12.5);
  CHECK(y[2] == 0.3);
  CHECK(y[3] == 0.2);
  const Eigen::VectorXd fb = auv.feedback_state(Eigen::Vector2d(3.0, 4.0), y);
  CHECK(fb.size() == 5);
  CHECK(fb[0] == 3.0);
  CHECK(fb[1] == 4.0);
  CHECK(fb[2] == 0.3);  // heading
  CHECK(fb[3] == 0.2);  // speed
  CHECK(fb[4] == 12.5); // depth
  const RelativeKinematics k = auv.relative(x, tg);
  CHECK(k.position.isApprox(Eigen::Vector2d(3.0, 4.0)));
  CHECK(k.velocity.isApprox(Eigen::Vector2d(0.2 * std::cos(0.3), 0.2 * std::sin(0.3))));
}

TEST_CASE("AUV input box: the speed rows and the surface row", "[auv]") {
  const AuvParams p;
  Auv auv(p);
  Feedback fb;
  fb.state = Eigen::VectorXd::Zero(5);
  fb.state[3] = 0.45;  // 0.05 below the speed bound: a <= 0.05 / 0.2 = 0.25
  fb.state[4] = 0.02;  // 2 cm deep: w >= -0.1 keeps it below the surface
  InputBox box = auv.input_box(fb, 0.2);
  CHECK(box.upper[0] == Approx(0.25));
  CHECK(box.lower[0] == -p.accel_max);
  CHECK(box.lower[1] == -p.turn_rate_max);
  CHECK(box.upper[1] == p.turn_rate_max);
  CHECK(box.lower[2] == Approx(-0.1));
  CHECK(box.upper[2] == p.heave_rate_max);

  fb.state[4] = 3.0;  // deep: the full heave range
  box = auv.input_box(fb, 0.2);
  CHECK(box.lower[2] == -p.heave_rate_max);

  fb.state[3] = 0.7;   // a noisy speed far beyond the bound: brake as hard as allowed
  fb.state[4] = -0.1;  // a noisy depth above the surface: dive as fast as allowed
  box = auv.input_box(fb, 0.2);
  CHECK(box.lower[0] == -p.accel_max);
  CHECK(box.upper[0] == -p.accel_max);
  CHECK(box.lower[2] == p.heave_rate_max);
  CHECK(box.upper[2] == p.heave_rate_max);
}

TEST_CASE("AUV's observability score is the unicycle's on the horizontal relative state", "[auv]") {
  Auv auv{AuvParams{}};
  const Vehicle& unicycle = test::fixture_vehicle("unicycle");
  TargetState tg{Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.1, -0.05), Eigen::Vector2d(0.0, 0.01), 0.5};
  Eigen::VectorXd x(5);
  x << 2.0, 1.5, 3.0, 0.7, 0.25;
  const double mine = auv.full_observability_inverse_condition(x, tg, Eigen::Vector3d::Zero());
  const double planar = unicycle.full_observability_inverse_condition(Eigen::Vector4d(2.0, 1.5, 0.7, 0.25), tg,
                                                                      Eigen::Vector2d::Zero());
  CHECK(mine == planar);
  CHECK(mine > 0.0);
}
