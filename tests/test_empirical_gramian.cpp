// The empirical observability Gramian (sim/empirical_gramian.hpp): the shift shortcut equals an
// actual re-simulation from perturbed initial positions, and known geometries give known
// conditioning.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "obs_track/sim/empirical_gramian.hpp"
#include "obs_track/vehicles/unicycle.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

// A unicycle run under random held inputs, recorded at dt, with a figure-8 target.
struct Run {
  std::vector<SampleRecord> samples;
  std::vector<Eigen::Vector2d> inputs;
};

Run random_run(const Eigen::Vector4d& x0, int n, double dt, test::RandomPoints& rng, double vmax) {
  Run run;
  Eigen::Vector4d x = x0;
  for (int k = 0; k < n; ++k) {
    SampleRecord s;
    s.t = k * dt;
    s.true_state = x;
    run.samples.push_back(s);
    const Eigen::Vector2d u(rng.uniform(-0.3, 0.3), rng.uniform(-0.7, 0.7));
    run.inputs.push_back(u);
    x = unicycle_step<double>(x, u[0], u[1], dt, vmax);
  }
  return run;
}

}  // namespace

TEST_CASE("empirical Gramian: shifting the record equals re-simulating perturbed starts", "[gramian]") {
  test::RandomPoints rng(9);
  const UnicycleParams params;
  const Unicycle vehicle(params);
  const FigureEight target(7.0, 3.0, 250.0, Eigen::Vector2d::Zero());
  const double dt = 0.2, eps = 0.01;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector4d x0(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 0.3));
    const Run run = random_run(x0, 10, dt, rng, params.speed_max);
    const Eigen::Matrix2d W = empirical_gramian(vehicle, target, run.samples, 0, 9, dt, eps);

    // emgr's recipe literally: perturb the initial state, simulate with the recorded inputs,
    // difference the outputs.
    Eigen::Matrix2d reference = Eigen::Matrix2d::Zero();
    std::vector<Eigen::Vector3d> plus[2], minus[2];
    for (int axis = 0; axis < 2; ++axis) {
      for (double sign : {1.0, -1.0}) {
        Eigen::Vector4d x = x0;
        x[axis] += sign * eps;
        for (int k = 0; k < 10; ++k) {
          const Eigen::Vector3d y = vehicle.measure(x, target.at(k * dt));
          (sign > 0 ? plus : minus)[axis].push_back(y);
          x = unicycle_step<double>(x, run.inputs[static_cast<std::size_t>(k)][0],
                                    run.inputs[static_cast<std::size_t>(k)][1], dt, params.speed_max);
        }
      }
    }
    for (std::size_t k = 0; k < 10; ++k) {
      Eigen::Matrix<double, 3, 2> dY;
      for (int axis = 0; axis < 2; ++axis) dY.col(axis) = plus[axis][k] - minus[axis][k];
      reference += dY.transpose() * dY * dt;
    }
    reference /= 4 * eps * eps;
    INFO("trial " << trial);
    REQUIRE((W - reference).norm() <= 1e-9 * reference.norm());
  }
}

TEST_CASE("empirical Gramian: a fixed line of sight is unobservable, a turning one is not", "[gramian]") {
  const Unicycle vehicle{UnicycleParams{}};
  const FigureEight parked(0.0, 0.0, 250.0, Eigen::Vector2d::Zero());  // a static target at the origin
  const double dt = 0.2;
  // Driving straight at the target: the line of sight never turns.
  std::vector<SampleRecord> straight;
  for (int k = 0; k < 10; ++k) {
    SampleRecord s;
    s.t = k * dt;
    s.true_state = Eigen::Vector4d(5.0 - 0.3 * s.t, 0.0, std::numbers::pi, 0.3);
    straight.push_back(s);
  }
  CHECK(inverse_condition_symmetric_2x2(empirical_gramian(vehicle, parked, straight, 0, 9, dt, 0.01)) < 1e-8);
  // Half an orbit around it, sampled evenly: the line of sight sweeps 180 degrees.
  std::vector<SampleRecord> orbit;
  for (int k = 0; k < 10; ++k) {
    SampleRecord s;
    s.t = k * dt;
    const double a = std::numbers::pi * k / 10.0;
    s.true_state = Eigen::Vector4d(std::cos(a), std::sin(a), a + std::numbers::pi / 2, 0.3);
    orbit.push_back(s);
  }
  CHECK(inverse_condition_symmetric_2x2(empirical_gramian(vehicle, parked, orbit, 0, 9, dt, 0.01)) ==
        Approx(1.0).epsilon(1e-3));
  const std::vector<double> series =
      empirical_gramian_inverse_condition(vehicle, parked, orbit, dt, EmpiricalGramianSettings{});
  REQUIRE(series.size() == 10);
  CHECK(series[0] == 0.0);  // one sample: rank one
  CHECK(series[9] == Approx(1.0).epsilon(1e-3));
}

TEST_CASE("symmetric 2x2 eigenvalue helpers", "[gramian]") {
  Eigen::Matrix2d m;
  m << 4, 1, 1, 2;
  const Eigen::Vector2d ev(3 - std::sqrt(2.0), 3 + std::sqrt(2.0));
  CHECK(largest_eigenvalue_2x2(m) == Approx(ev[1]));
  CHECK(inverse_condition_symmetric_2x2(m) == Approx(ev[0] / ev[1]));
  CHECK(inverse_condition_symmetric_2x2(Eigen::Matrix2d::Zero()) == 0.0);
}
