// The empirical observability Gramian (sim/empirical_gramian.hpp): the shift shortcut equals an
// actual re-simulation from perturbed initial positions, known geometries give known
// conditioning, and the scenario's `scores` keys set the window and perturbation of a run's score.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/empirical_gramian.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/vehicles/unicycle/unicycle_params.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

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
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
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
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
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

// --- the scenario's `scores` section ----------------------------------------------------------

namespace {

// A 40 s run (201 samples) of `vehicle`'s default scenario with the given Gramian settings.
RunRecord short_run(VehicleKind vehicle, FeedbackKind feedback, int window, double perturbation) {
  Scenario sc = default_scenario(vehicle);
  sc.simulation.duration = 40.0;
  sc.feedback = feedback;
  sc.scores.gramian_window = window;
  sc.scores.gramian_perturbation = perturbation;
  return run_closed_loop(sc);
}

double gramian_score(VehicleKind vehicle, FeedbackKind feedback, int window, double perturbation) {
  return compute_metrics(short_run(vehicle, feedback, window, perturbation)).obs_score_gramian_s;
}

}  // namespace

TEST_CASE("the scores defaults are the Gramian's former constants, 10 samples and 1 cm", "[gramian][closed_loop]") {
  CHECK(ScoreParams{}.gramian_window == 10);
  CHECK(ScoreParams{}.gramian_perturbation == 0.01);
  CHECK(EmpiricalGramianSettings{}.window == 10);
  CHECK(EmpiricalGramianSettings{}.epsilon == 0.01);
  for (VehicleKind vehicle : kVehicleKinds) {
    INFO(to_string(vehicle));
    CHECK(default_scenario(vehicle).scores.gramian_window == 10);
    CHECK(default_scenario(vehicle).scores.gramian_perturbation == 0.01);
  }
  // A run with the defaults records exactly what the constants gave.
  Scenario sc = default_scenario(VehicleKind::unicycle);
  sc.simulation.duration = 40.0;
  const RunRecord record = run_closed_loop(sc);
  const LoopParts parts = build_parts(sc);
  const std::vector<double> constants = empirical_gramian_inverse_condition(
      *parts.vehicle, *parts.target, record.samples, sc.simulation.dt, EmpiricalGramianSettings{10, 0.01});
  REQUIRE(constants.size() == record.samples.size());
  for (std::size_t k = 0; k < constants.size(); ++k) REQUIRE(record.samples[k].gramian_inv_cond == constants[k]);
}

TEST_CASE("scores.gramian_window and gramian_perturbation change the run's Gramian score, and nothing else",
          "[gramian][closed_loop]") {
  const VehicleKind unicycle = VehicleKind::unicycle;
  const FeedbackKind output = FeedbackKind::output, state = FeedbackKind::state;
  // Output feedback without a barrier keeps the tracker 0.23 m or more from the target.
  const double base = gramian_score(unicycle, output, 10, 0.01);  // 0.685 s
  REQUIRE(base > 0.0);
  // A longer window sums more line-of-sight directions, so W is better conditioned; a window of
  // two samples sees the line of sight barely turn (0.024 s, 0.685 s, 2.39 s).
  CHECK(gramian_score(unicycle, output, 30, 0.01) > 2.0 * base);
  CHECK(gramian_score(unicycle, output, 2, 0.01) < 0.1 * base);
  // Far from the target the range is nearly linear over 1 cm: a smaller perturbation converges
  // to the linearisation (0.68546 s at 1 mm), a perturbation of 1 m does not (0.541 s).
  const double fine = gramian_score(unicycle, output, 10, 0.001);
  CHECK(fine != base);
  CHECK(fine == Approx(base).epsilon(1e-3));
  CHECK(gramian_score(unicycle, output, 10, 1.0) < 0.9 * base);
  // With state feedback the tracker comes within 0.05 mm of the target, closer than any of
  // these perturbations, and the score depends on it strongly (5.8 s at 1 cm, 9.1 s at 1 mm).
  CHECK(gramian_score(unicycle, state, 10, 0.001) > 1.2 * gramian_score(unicycle, state, 10, 0.01));
  // The glider's score takes the same settings.
  const double glider = gramian_score(VehicleKind::glider, output, 10, 0.01);
  CHECK(gramian_score(VehicleKind::glider, output, 30, 0.01) > glider);
  CHECK(gramian_score(VehicleKind::glider, output, 10, 1.0) != glider);

  // The score is computed after the run: the run itself is unchanged.
  const RunRecord a = short_run(unicycle, output, 10, 0.01), b = short_run(unicycle, output, 40, 0.5);
  REQUIRE(a.samples.size() == b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    REQUIRE(a.samples[k].true_state == b.samples[k].true_state);
    REQUIRE(a.samples[k].u == b.samples[k].u);
    REQUIRE(a.samples[k].estimate == b.samples[k].estimate);
  }
}

TEST_CASE("the online Gramian window equals the window sum recomputed from scratch, to the bit", "[gramian]") {
  // Each sample's term is computed once and the window summed from a ring; the score must be
  // what summing the whole window again at every sample gives (empirical_gramian), exactly,
  // for every registered vehicle, at the start of the run (short windows) and after.
  for (VehicleKind vehicle : kVehicleKinds) {
    INFO(to_string(vehicle));
    for (int window : {1, 2, 10, 37}) {
      Scenario sc = default_scenario(vehicle);
      sc.simulation.duration = 20.0;
      sc.scores.gramian_window = window;
      const RunRecord record = run_closed_loop(sc);
      const LoopParts parts = build_parts(sc);
      const double eps = sc.scores.gramian_perturbation;
      const std::size_t n = static_cast<std::size_t>(window);
      for (std::size_t k = 0; k < record.samples.size(); ++k) {
        const std::size_t first = k + 1 >= n ? k + 1 - n : 0;
        const double from_scratch = inverse_condition_symmetric_2x2(
            empirical_gramian(*parts.vehicle, *parts.target, record.samples, first, k, sc.simulation.dt, eps));
        REQUIRE(record.samples[k].gramian_inv_cond == from_scratch);
      }
    }
  }
}
