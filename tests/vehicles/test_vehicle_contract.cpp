// The vehicle contract, stamped out over every registered vehicle: each VehicleKind
// of kVehicleKinds is built by the composition root (build_parts) from its default scenario, so a
// new vehicle is under test the day it is registered, with no line here. What every barrier,
// controller and the closed loop rely on, through the Vehicle interface alone:
// - its layouts agree: plant size and state names, measurement and names, input box and names;
// - relative() and relative_motion() describe the same relative position and velocity;
// - its dynamics: the relative motion's velocity v_r(u) and acceleration a_r(u), stated exactly
//   in the held input u (vehicles/relative_motion.hpp), are the first and second time derivatives
//   of the relative position along the plant's own right-hand side with u held and the target on
//   its path, by central finite differences;
// - the full observability score is an inverse condition number, in [0, 1];
// - its estimator's model is its plant's: started on the truth, fed exact measurements, it stays
//   on the truth.
// The states are those of a run: the plant integrated by CVODE from the scenario's initial state
// under random inputs drawn in the vehicle's own input box, each held for a few samples.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/sim/rk4_step.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/control/barriers/barrier_kind.hpp"
#include "obs_track/math/small_qp.hpp"
#include "obs_track/vehicles/vehicle_facts.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

// A state of a run, the time and target there, and an input in the box at that state.
struct Sample {
  double t;
  Eigen::VectorXd x;
  TargetState target;
  Feedback feedback;
  Eigen::VectorXd u;
};

// What a controller sees at true state x: noise-free measurements, the true relative position.
Feedback feedback_at(const Vehicle& vehicle, double t, const Eigen::VectorXd& x, const TargetState& target) {
  Feedback fb;
  fb.t = t;
  fb.target = target;
  fb.state = vehicle.feedback_state(vehicle.relative(x, target).position, vehicle.measure(x, target));
  return fb;
}

Eigen::VectorXd uniform_in(test::RandomPoints& rng, const InputBox& box) {
  Eigen::VectorXd u(box.lower.size());
  for (int i = 0; i < u.size(); ++i) u[i] = rng.uniform(box.lower[i], box.upper[i]);
  return u;
}

// `count` states along a run of the scenario's vehicle under random held inputs, one every
// `hold` samples, with a fresh random input in the box at each.
std::vector<Sample> run_samples(const Scenario& sc, const LoopParts& parts, unsigned seed, int count, int hold) {
  const Vehicle& vehicle = *parts.vehicle;
  const double dt = sc.simulation.dt;
  std::unique_ptr<Plant> plant = vehicle.make_plant();
  CvodeIntegrator integrator(*plant, sc.integrator);
  test::RandomPoints rng(seed);
  std::vector<Sample> out;
  Eigen::VectorXd x = parts.initial_state;
  Eigen::VectorXd u;
  double t = 0.0;
  for (int k = 0; static_cast<int>(out.size()) < count; ++k) {
    const TargetState target = parts.target->at(t);
    const Feedback fb = feedback_at(vehicle, t, x, target);
    const InputBox box = vehicle.input_box(fb, dt);
    if (k % hold == 0) {
      u = uniform_in(rng, box);
      if (k > 0) out.push_back({t, x, target, fb, uniform_in(rng, box)});
    }
    plant->hold(u.cwiseMax(box.lower).cwiseMin(box.upper));
    integrator.advance(t, t + dt, x);
    t += dt;
  }
  return out;
}

// The plant's state tau seconds on (or back) with u held: RK4 on its right-hand side, from the
// state its segment starts in. Empty when one of its events (a mode switch, such as a speed
// reaching its bound) falls within the interval: the derivatives are one-sided there.
std::optional<Eigen::VectorXd> moved(const Vehicle& vehicle, const Sample& s, double tau) {
  std::unique_ptr<Plant> plant = vehicle.make_plant();
  plant->hold(s.u);
  Eigen::VectorXd x = s.x;
  plant->begin_segment(s.t, x.data());
  // The segment starts in another mode (a plant with events); a plant without events may set its
  // state to the held input there (the speed a speed-commanded vehicle holds).
  if (x != s.x && plant->event_count() > 0) return std::nullopt;
  const int events = plant->event_count();
  Eigen::VectorXd g0(events), g1(events);
  plant->events(s.t, x.data(), g0.data());
  const int n = 20;
  const double h = tau / n;
  const int m = static_cast<int>(x.size());
  Rk4Workspace rk4(m);
  for (int i = 0; i < n; ++i) {
    const double t = s.t + i * h;
    rk4_step(*plant, t, h, x, rk4);
  }
  plant->events(s.t + tau, x.data(), g1.data());
  for (int i = 0; i < events; ++i)
    if ((g0[i] > 0.0) != (g1[i] > 0.0)) return std::nullopt;
  return x;
}

// The relative position (3D: z the depth difference) of the relative motion at the true state.
Eigen::Vector3d relative_position(const Vehicle& vehicle, const TargetPath& path, const Sample& s, double tau,
                                  const Eigen::VectorXd& x) {
  const TargetState target = path.at(s.t + tau);
  return vehicle.relative_motion(feedback_at(vehicle, s.t + tau, x, target)).position;
}

}  // namespace

// What a vehicle's Part declares (vehicles/vehicle_registry.hpp) is what the vehicle does: its
// input count (which sizes the filter's QP), which measurement is the range, and each optional
// capability a barrier may need (control/barriers/barrier_part.hpp). A capability declared
// absent is reported as skipped, so the contract's reach is visible in the test's output.
TEST_CASE("vehicle contract: every registered vehicle's declared part matches the vehicle", "[vehicles][contract]") {
  for (const VehicleKind kind : kVehicleKinds) {
    DYNAMIC_SECTION("vehicle " << to_string(kind)) {
      const Scenario sc = default_scenario(kind);
      const LoopParts parts = build_parts(sc);
      const Vehicle& vehicle = *parts.vehicle;
      {
        const VehicleFacts& part = facts_of(kind);
        CHECK(vehicle.input_names().size() == static_cast<std::size_t>(part.input_count));
        // The filter's QP holds every input and a slack per barrier (sim/build_parts.cpp checks the
        // registry's largest at compile time).
        CHECK(part.input_count + static_cast<int>(kBarrierCount) <= kSmallQpMaxVariables);
        const Eigen::Index range = vehicle.range_measurement();
        REQUIRE(range >= 0);
        REQUIRE(static_cast<std::size_t>(range) < vehicle.measurement_names().size());
        CHECK(vehicle.measurement_names()[static_cast<std::size_t>(range)] == "range");
        const std::vector<Sample> samples = run_samples(sc, parts, 5, 3, 5);
        REQUIRE(!samples.empty());
        const Sample& s = samples.back();
        // The true range is the measurement at range_measurement() (noise-free).
        const Eigen::Vector3d p = vehicle.relative_motion(s.feedback).position;
        CHECK(vehicle.measure(s.x, s.target)[range] == Approx(p.norm()).epsilon(1e-12));
        const VehicleCapabilities& c = part.capabilities;
        CHECK(c.braking_deceleration == vehicle.braking_deceleration(s.feedback).has_value());
        CHECK(c.backup_model == (vehicle.backup_model(s.feedback, BackupLaw::brake) != nullptr));
        CHECK(c.covariance_model == (parts.estimator->covariance_model(sc.simulation.dt) != nullptr));
        const MotionGain& vg = vehicle.relative_motion(s.feedback).velocity_gain;
        CHECK(c.acceleration_input == (vg.size() == 0 || vg.topRows(2).isZero(0.0)));
        if (!c.braking_deceleration) WARN("skipped: vehicle " << to_string(kind) << " has no braking deceleration");
        if (!c.backup_model) WARN("skipped: vehicle " << to_string(kind) << " has no backup model");
        if (!c.covariance_model) WARN("skipped: vehicle " << to_string(kind) << " has no estimator covariance model");
        if (!c.acceleration_input) WARN("skipped: vehicle " << to_string(kind) << " is commanded in velocity (no det_op, inverse_condition)");
      }
    }
  }
}

TEST_CASE("vehicle contract: every registered vehicle's layouts and relative kinematics agree", "[vehicles][contract]") {
  for (const VehicleKind kind : kVehicleKinds) {
    INFO("vehicle " << to_string(kind));
    const Scenario sc = default_scenario(kind);
    const LoopParts parts = build_parts(sc);
    const Vehicle& vehicle = *parts.vehicle;
    REQUIRE(std::string(vehicle.name()) == to_string(kind));
    const std::unique_ptr<Plant> plant = vehicle.make_plant();
    REQUIRE(plant->size() == parts.initial_state.size());
    REQUIRE(vehicle.state_names().size() == static_cast<std::size_t>(plant->size()));
    REQUIRE(vehicle.derived_names().size() == static_cast<std::size_t>(vehicle.derived(parts.initial_state).size()));
    for (const Sample& s : run_samples(sc, parts, 21, 30, 5)) {
      INFO("t = " << s.t);
      REQUIRE(s.x.allFinite());
      REQUIRE(vehicle.measure(s.x, s.target).size() == static_cast<Eigen::Index>(vehicle.measurement_names().size()));
      const InputBox box = vehicle.input_box(s.feedback, sc.simulation.dt);
      REQUIRE(box.lower.size() == static_cast<Eigen::Index>(vehicle.input_names().size()));
      REQUIRE(box.upper.size() == box.lower.size());
      REQUIRE((box.lower.array() <= box.upper.array()).all());

      const RelativeKinematics rel = vehicle.relative(s.x, s.target);
      const RelativeMotion motion = vehicle.relative_motion(s.feedback);
      REQUIRE(motion.inputs() == box.lower.size());
      const double scale = 1.0 + rel.position.norm();
      CHECK((motion.position.head<2>() - rel.position).norm() <= 1e-12 * scale);
      // A vehicle commanded in velocity moves at the input it holds: relative() reports the
      // velocity of the last sample's input, relative_motion() the next one's (s.u), so they
      // agree in position only; its v_r(u) is checked against the plant below.
      const bool acceleration_input = facts_of(kind).capabilities.acceleration_input;
      if (acceleration_input)
        CHECK((motion.velocity_at(s.u).head<2>() - rel.velocity).norm() <= 1e-12 * (1.0 + rel.velocity.norm()));

      // depth(): the range to a target at the vehicle's own horizontal position and depth 0.
      TargetState overhead{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
      overhead.position = vehicle.relative(s.x, overhead).position;
      const double overhead_range = vehicle.measure(s.x, overhead)[vehicle.range_measurement()];
      CHECK(std::fabs(overhead_range - std::fabs(vehicle.depth(s.x))) <= 1e-9 * (1.0 + overhead_range));
      const double score = vehicle.full_observability_inverse_condition(s.x, s.target, s.u);
      CHECK(score >= 0.0);
      CHECK(score <= 1.0 + 1e-12);
    }
  }
}

TEST_CASE("vehicle contract: every registered vehicle's v_r(u) and a_r(u) are the derivatives of its plant's motion",
          "[vehicles][contract]") {
  for (const VehicleKind kind : kVehicleKinds) {
    INFO("vehicle " << to_string(kind));
    const Scenario sc = default_scenario(kind);
    const LoopParts parts = build_parts(sc);
    const Vehicle& vehicle = *parts.vehicle;
    // The first difference at 0.1 ms (its error h^2/6 of the jerk, 1e-9 m/s at the glider's
    // 1 m/s^3), the second at 0.5 ms (its roundoff about 1e-16 |p| / h^2, 4e-9 m/s^2 at 10 m):
    // both far below the tolerances.
    const double h1 = 1e-4, h2 = 5e-4;
    int checked = 0;
    double worst_velocity = 0.0, worst_acceleration = 0.0;
    for (const Sample& s : run_samples(sc, parts, 22, 40, 5)) {
      std::array<Eigen::Vector3d, 5> p;  // at -h2, -h1, 0, h1, h2
      const std::array<double, 5> taus{-h2, -h1, 0.0, h1, h2};
      bool smooth = true;
      for (std::size_t i = 0; i < taus.size() && smooth; ++i) {
        const auto x = taus[i] == 0.0 ? std::optional<Eigen::VectorXd>(s.x) : moved(vehicle, s, taus[i]);
        if (x) p[i] = relative_position(vehicle, *parts.target, s, taus[i], *x);
        smooth = x.has_value();
      }
      if (!smooth) continue;
      const RelativeMotion motion = vehicle.relative_motion(s.feedback);
      const Eigen::Vector3d v = motion.velocity_at(s.u), a = motion.acceleration_at(s.u);
      const Eigen::Vector3d p0 = p[2];
      const Eigen::Vector3d v_fd = (p[3] - p[1]) / (2 * h1), a_fd = (p[4] - 2 * p0 + p[0]) / (h2 * h2);
      INFO("t = " << s.t << ", u = " << s.u.transpose() << "\nv_r " << v.transpose() << " numeric "
                  << v_fd.transpose() << "\na_r " << a.transpose() << " numeric " << a_fd.transpose());
      CHECK((p0 - motion.position).norm() == 0.0);
      CHECK((v - v_fd).norm() <= 1e-7 * (1.0 + v.norm()));
      CHECK((a - a_fd).norm() <= 1e-6 + 1e-4 * a.norm());
      worst_velocity = std::max(worst_velocity, (v - v_fd).norm());
      worst_acceleration = std::max(worst_acceleration, (a - a_fd).norm());
      ++checked;
    }
    INFO("checked " << checked << ", worst |v_r - fd| " << worst_velocity << ", |a_r - fd| " << worst_acceleration);
    CHECK(checked >= 30);
  }
}

TEST_CASE("vehicle contract: every registered vehicle's estimator, started on the truth and fed exact measurements, "
          "stays on it",
          "[vehicles][contract][ekf]") {
  // The estimator's prediction model is the plant's (the unicycle's and the AUV's exact step;
  // the glider's trapezoid rule on its measured velocity, second order in dt): noise-free
  // measurements and a true initial mean leave only that model's error, which the range
  // updates keep from growing (60 s under random inputs: 3e-8 m for the unicycle and the AUV,
  // CVODE's tolerance; 2.5 mm for the glider). A prediction that moved the target the wrong way
  // walks off by 5 to 15 m.
  for (const VehicleKind kind : kVehicleKinds) {
    INFO("vehicle " << to_string(kind));
    Scenario sc = default_scenario(kind);
    sc.initial.estimate_offset = {0.0, 0.0};
    const LoopParts parts = build_parts(sc);
    const Vehicle& vehicle = *parts.vehicle;
    Estimator& estimator = *parts.estimator;
    const double dt = sc.simulation.dt;
    std::unique_ptr<Plant> plant = vehicle.make_plant();
    CvodeIntegrator integrator(*plant, sc.integrator);
    test::RandomPoints rng(23);
    Eigen::VectorXd x = parts.initial_state, u;
    double worst_position = 0.0, worst_velocity = 0.0;
    for (int k = 0; k <= 300; ++k) {  // 60 s
      const double t = k * dt;
      const TargetState target = parts.target->at(t);
      estimator.update(vehicle.measure(x, target));
      const RelativeKinematics truth = vehicle.relative(x, target);
      worst_position = std::max(worst_position, (estimator.relative_position() - truth.position).norm());
      worst_velocity = std::max(worst_velocity, (estimator.relative_kinematics(target).velocity - truth.velocity).norm());
      REQUIRE(estimator.belief().mean.allFinite());
      // The state starts with the relative position, whose covariance is the belief's top-left
      // block: what the scores and the barriers read.
      REQUIRE(estimator.belief().mean.head<2>() == estimator.relative_position());
      const InputBox box = vehicle.input_box(feedback_at(vehicle, t, x, target), dt);
      if (k % 5 == 0) u = uniform_in(rng, box);
      const Eigen::VectorXd applied = u.cwiseMax(box.lower).cwiseMin(box.upper);
      plant->hold(applied);
      integrator.advance(t, t + dt, x);
      estimator.predict(applied, dt, target, parts.target->at(t + dt));
    }
    INFO("worst |estimate - truth|: position " << worst_position << " m, velocity " << worst_velocity << " m/s");
    CHECK(worst_position <= 1e-2);
    CHECK(worst_velocity <= 1e-3);
  }
}
