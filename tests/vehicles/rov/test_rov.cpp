// The holonomic ROV (vehicles/rov/): its exact step against the right-hand side (finite
// differences) and against CVODE, its relative acceleration against an independent
// differentiation of the world velocity, its measurements, input box and backup model.

#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/vehicles/rov/rov.hpp"
#include "obs_track/vehicles/rov/rov_backup.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

using Vector8 = Eigen::Matrix<double, 8, 1>;

Eigen::VectorXd rhs_of(Plant& plant, const Eigen::VectorXd& x) {
  Eigen::VectorXd xdot(8);
  plant.rhs(0.0, x.data(), xdot.data());
  return xdot;
}

Vector8 random_state(test::RandomPoints& rng, const RovParams& p) {
  Vector8 s;
  s << rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(0.5, 4.0), rng.uniform(-3.1, 3.1),
      rng.uniform(-p.surge_max, p.surge_max), rng.uniform(-p.sway_max, p.sway_max), rng.uniform(-p.heave_max, p.heave_max),
      rng.uniform(-p.yaw_rate_max, p.yaw_rate_max);
  return s;
}

Eigen::Vector4d random_input(test::RandomPoints& rng, const RovParams& p) {
  return Eigen::Vector4d(rng.uniform(-p.surge_max, p.surge_max), rng.uniform(-p.sway_max, p.sway_max),
                         rng.uniform(-p.heave_max, p.heave_max), rng.uniform(-p.yaw_rate_max, p.yaw_rate_max));
}

}  // namespace

TEST_CASE("ROV plant: the right-hand side is the derivative of the exact step", "[rov]") {
  const RovParams p;
  Rov rov(p);
  std::unique_ptr<Plant> plant = rov.make_plant();
  test::RandomPoints rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Vector8 s = random_state(rng, p);
    const Eigen::Vector4d u = random_input(rng, p);
    plant->hold(u);
    // Second-order one-sided difference of the exact step: (4 s(h) - s(2h) - 3 s(0)) / (2 h).
    const double h = 1e-4;
    const Vector8 fd = (4.0 * rov_step(p, s, u, h) - rov_step(p, s, u, 2.0 * h) - 3.0 * s) / (2.0 * h);
    REQUIRE((fd - rhs_of(*plant, s)).norm() < 1e-7);
  }
}

TEST_CASE("ROV plant integrated by CVODE over a sample is the exact step", "[rov]") {
  RovParams p;
  SECTION("default time constants") {}
  SECTION("fast responses: a tenth of a second") {
    p.surge_time_constant = p.sway_time_constant = p.heave_time_constant = p.yaw_rate_time_constant = 0.1;
  }
  Rov rov(p);
  std::unique_ptr<Plant> plant = rov.make_plant();
  IntegratorParams tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-12;
  CvodeIntegrator integrator(*plant, tight);
  test::RandomPoints rng(12);
  for (int trial = 0; trial < 30; ++trial) {
    const Vector8 s = random_state(rng, p);
    const Eigen::Vector4d u = random_input(rng, p);
    plant->hold(u);
    Eigen::VectorXd x = s;
    integrator.advance(0.0, 0.2, x);
    const Vector8 exact = rov_step(p, s, u, 0.2);
    INFO("trial " << trial << " cvode " << x.transpose() << "\nexact " << exact.transpose());
    REQUIRE((x - exact).norm() < 1e-8);
    // The velocities stay in the box: a first-order response from inside it to a command in it.
    CHECK(std::abs(x[4]) <= p.surge_max);
    CHECK(std::abs(x[5]) <= p.sway_max);
  }
}

TEST_CASE("ROV: the displacement maps are exact for a constant heading (closed form)", "[rov]") {
  // With r0 = r_cmd = 0 the heading is constant and int_0^h e^(-s/T) ds = T (1 - e^(-h/T)).
  const RovParams p;
  const double psi = 0.7, h = 0.2;
  const RovHorizontalMaps m = rov_horizontal_maps(p, psi, 0.0, 0.0, h);
  const Eigen::Matrix2d R = (Eigen::Matrix2d() << std::cos(psi), -std::sin(psi), std::sin(psi), std::cos(psi)).finished();
  const double iu = p.surge_time_constant * (1.0 - std::exp(-h / p.surge_time_constant));
  const double iv = p.sway_time_constant * (1.0 - std::exp(-h / p.sway_time_constant));
  const Eigen::Matrix2d expected_velocity = R * Eigen::Vector2d(iu, iv).asDiagonal();
  const Eigen::Matrix2d expected_command = R * Eigen::Vector2d(h - iu, h - iv).asDiagonal();
  CHECK((m.from_velocity - expected_velocity).norm() < 1e-15);
  CHECK((m.from_command - expected_command).norm() < 1e-15);
}

TEST_CASE("ROV: relative acceleration against central differences of the world velocity", "[rov]") {
  // An independent differentiation: the world velocity R(psi(t)) [u(t), v(t)] along the exact
  // step, differenced in t, against relative_motion's a_r(u) (the target at rest here).
  const RovParams p;
  Rov rov(p);
  test::RandomPoints rng(13);
  for (int trial = 0; trial < 40; ++trial) {
    const Vector8 s = random_state(rng, p);
    const Eigen::Vector4d u = random_input(rng, p);
    const TargetState target{Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 1.0};
    auto world_velocity = [&](double t) {
      const Vector8 x = rov_step(p, s, u, t);
      return Eigen::Vector3d(x[4] * std::cos(x[3]) - x[5] * std::sin(x[3]), x[4] * std::sin(x[3]) + x[5] * std::cos(x[3]),
                             x[6]);
    };
    const double h = 1e-5;
    const Eigen::Vector3d fd = (4.0 * world_velocity(h) - world_velocity(2.0 * h) - 3.0 * world_velocity(0.0)) / (2.0 * h);
    Feedback fb;
    fb.target = target;
    fb.state = rov.feedback_state(rov.relative(s, target).position, rov.measure(s, target));
    const RelativeMotion m = rov.relative_motion(fb);
    CHECK((m.acceleration_at(u) - fd).norm() < 1e-7);
    // The yaw-rate command does not reach the acceleration (the yaw rate is a state).
    CHECK(m.acceleration_gain.col(3).norm() == 0.0);
    CHECK_FALSE(m.velocity_depends_on_input());
  }
}

TEST_CASE("ROV: measurements, feedback state and input box", "[rov]") {
  const RovParams p;
  Rov rov(p);
  Vector8 x;
  x << 4.0, 3.0, 2.0, 0.5, 0.4, -0.1, 0.05, 0.2;
  const TargetState target{Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  const Eigen::VectorXd y = rov.measure(x, target);
  REQUIRE(y.size() == 7);
  CHECK(y[0] == Approx(std::sqrt(9.0 + 16.0 + 4.0)));
  CHECK(y[1] == 2.0);
  CHECK(y[2] == 0.5);
  CHECK(y[3] == 0.2);
  CHECK(y[4] == 0.4);
  CHECK(y[5] == -0.1);
  CHECK(y[6] == 0.05);
  Feedback fb;
  fb.target = target;
  fb.state = rov.feedback_state(Eigen::Vector2d(3.0, 4.0), y);
  REQUIRE(fb.state.size() == 8);
  CHECK(fb.state[7] == 2.0);
  const InputBox box = rov.input_box(fb, 0.2);
  CHECK(box.lower[0] == -p.surge_max);
  CHECK(box.upper[1] == p.sway_max);
  CHECK(box.lower[2] == -p.heave_max);  // 2 m down: the surface row does not bind
  CHECK(box.upper[3] == p.yaw_rate_max);
  // Near the surface and rising: the heave row keeps the depth at the next sample >= 0.
  x[2] = 0.02;
  x[6] = -0.2;
  fb.state = rov.feedback_state(Eigen::Vector2d(3.0, 4.0), rov.measure(x, target));
  const InputBox near = rov.input_box(fb, 0.2);
  CHECK(near.lower[2] > -p.heave_max);
  Eigen::Vector4d u(0.0, 0.0, near.lower[2], 0.0);
  CHECK(rov_step(p, x, u, 0.2)[2] == Approx(0.0).margin(1e-12));
}

TEST_CASE("ROV backup model: the plant's equations, the brake at rest within its time", "[rov][backup]") {
  const RovParams p;
  Rov rov(p);
  test::RandomPoints rng(14);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector8 s = random_state(rng, p);
    const TargetState target{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.1, -0.05), Eigen::Vector2d::Zero(), 0.5};
    Feedback fb;
    fb.target = target;
    fb.state = rov.feedback_state(rov.relative(s, target).position, rov.measure(s, target));
    const std::unique_ptr<BackupModel> model = rov.backup_model(fb, BackupLaw::brake);
    Eigen::VectorXd x = model->initial_state(), u, dx;
    // Its derivative is the plant's (the plant's state differs by the target's position and depth).
    std::unique_ptr<Plant> plant = rov.make_plant();
    const Eigen::Vector4d held = random_input(rng, p);
    plant->hold(held);
    model->derivative(x, held, dx);
    CHECK((dx - rhs_of(*plant, s)).norm() < 1e-14);
    // Braking with RK4 at the rollout step: at rest after 3 s (T ln 2 + a step per axis at most).
    const double step = 0.05;
    for (int k = 0; k < 60; ++k) {
      model->backup_input(x, Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Vector3d(0.1, -0.05, 0.0), step, u);
      for (int i = 0; i < 4; ++i) {
        CHECK(u[i] >= -1.0 - 1e-12);  // within the box (the largest bound is 1)
        CHECK(u[i] <= 1.0 + 1e-12);
      }
      Eigen::VectorXd k1, k2, k3, k4;
      model->derivative(x, u, k1);
      model->derivative(x + 0.5 * step * k1, u, k2);
      model->derivative(x + 0.5 * step * k2, u, k3);
      model->derivative(x + step * k3, u, k4);
      x += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    CHECK(x.tail<4>().norm() < 1e-3);
  }
  CHECK(rov.braking_deceleration(Feedback{}).value() == Approx(p.sway_max / p.sway_time_constant));
}
