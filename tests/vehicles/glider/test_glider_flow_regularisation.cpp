// The glider's flow angles at zero and reversed flow (docs/model/glider.md, "Zero and reversed
// flow"): off by default (the plain model); on, the regularised angles equal
// the plain ones in forward flow, the
// hydrodynamic accelerations and their derivatives are continuous through pure sideslip
// (v1 = v3 = 0), the reversed-flow cut (v1 < 0, v3 = 0) and the edge of the regularised zone,
// and CVODE integrates a stall into a tail slide, sideways motion through pure sideslip and
// across the cut, and a roll-over.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// The regularisation on, at the scale the study was run with (the default is off).
GliderParams regularised() {
  GliderParams p;
  p.flow_scale = 0.01;
  return p;
}

// [v', omega'] at body velocity v, with a fixed attitude, rate and input.
Vector6d accelerations(const GliderParams& p, const Eigen::Vector3d& v) {
  const Eigen::Matrix3d R = rotation_from_euler(0.3, -0.4, 1.0);
  const GliderAccelerations a = glider_accelerations(p, R, v, Eigen::Vector3d(0.05, -0.1, 0.2), {0.04, 0.01, 0.3});
  Vector6d out;
  out << a.v_dot, a.omega_dot;
  return out;
}

// d accelerations / d v by central differences with step h.
Eigen::Matrix<double, 6, 3> jacobian(const GliderParams& p, const Eigen::Vector3d& v, double h) {
  Eigen::Matrix<double, 6, 3> J;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
    J.col(i) = (accelerations(p, v + e) - accelerations(p, v - e)) / (2.0 * h);
  }
  return J;
}

// The largest jump, across v0 along each of a few directions, of the accelerations (per unit of
// the distance crossed) and of their Jacobian, from v0 - d e to v0 + d e.
struct Jumps {
  double value = 0.0, jacobian = 0.0;
};

Jumps jumps_across(const GliderParams& p, const Eigen::Vector3d& v0, double d) {
  Jumps j;
  const std::vector<Eigen::Vector3d> directions = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                                   Eigen::Vector3d(1.0, 0.3, -0.7).normalized(),
                                                   Eigen::Vector3d(-0.6, 0.2, 1.0).normalized()};
  for (const Eigen::Vector3d& e : directions) {
    j.value = std::max(j.value, (accelerations(p, v0 + d * e) - accelerations(p, v0 - d * e)).norm() / (2.0 * d));
    j.jacobian = std::max(j.jacobian, (jacobian(p, v0 + d * e, 1e-2 * d) - jacobian(p, v0 - d * e, 1e-2 * d)).norm());
  }
  return j;
}

// The singular points of atan2(v3, v1) the regularisation must smooth: pure sideslip at speed,
// the fluid at rest, the reversed-flow cut, and the edge of the regularised zone.
const std::vector<Eigen::Vector3d> kSingularPoints = {
    Eigen::Vector3d(0.0, 0.2, 0.0), Eigen::Vector3d(0.0, -0.05, 0.0), Eigen::Vector3d::Zero(),
    Eigen::Vector3d(-0.15, 0.02, 0.0), Eigen::Vector3d(0.01, 0.1, 0.002)};

Eigen::VectorXd packed(const GliderState& s) {
  Eigen::VectorXd x(kGliderStateSize);
  pack_glider_state(s, x.data());
  return x;
}

// What a CVODE run through the singular region went through: the least in-plane speed
// |(v1, v3)| as a fraction of the speed, and the samples where v3 changed sign while v1 < 0
// (crossing the cut where atan2 jumps from +180 to -180 deg).
struct Passage {
  double least_in_plane_fraction = 1.0;
  int reversed_cut_crossings = 0;
  int reversed_samples = 0;
  double least_r33 = 1.0;  // cos(roll) cos(pitch): negative upside down
  bool finite = true;
};

Passage integrate(const GliderParams& p, const GliderState& start, const Eigen::Vector3d& input, double duration) {
  const Glider vehicle(p);
  auto plant = vehicle.make_plant();
  CvodeIntegrator integrator(*plant, IntegratorParams{});
  Eigen::VectorXd x = packed(start);
  plant->hold(input);
  Passage pass;
  const double dt = 0.05;
  Eigen::Vector3d previous = start.velocity;
  for (int k = 0; k * dt < duration; ++k) {
    integrator.advance(k * dt, (k + 1) * dt, x);  // throws on a CVODE failure
    const Eigen::Vector3d v = unpack_glider_state(x.data()).velocity;
    pass.least_r33 = std::min(pass.least_r33, unpack_glider_state(x.data()).rotation(2, 2));
    pass.finite = pass.finite && x.allFinite();
    if (v.norm() > 1e-3) pass.least_in_plane_fraction = std::min(pass.least_in_plane_fraction, std::hypot(v.x(), v.z()) / v.norm());
    if (v.x() < 0.0) ++pass.reversed_samples;
    if (v.x() < 0.0 && previous.x() < 0.0 && v.z() * previous.z() < 0.0) ++pass.reversed_cut_crossings;
    previous = v;
  }
  return pass;
}

}  // namespace

TEST_CASE("regularised flow: off by default, the plain angles everywhere", "[glider][flow]") {
  const GliderParams p;
  REQUIRE(p.flow_scale == 0.0);
  test::RandomPoints rng(18);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d v(rng.uniform(-0.5, 0.5), rng.uniform(-0.2, 0.2), rng.uniform(-0.3, 0.3));
    const FlowAngles plain = flow_angles(v);
    const FlowFrame f = regularised_flow(v, p.flow_scale);
    REQUIRE(f.alpha == plain.alpha);
    REQUIRE(f.beta == plain.beta);
  }
}

TEST_CASE("regularised flow: the plain angles in forward flow, bit for bit", "[glider][flow]") {
  const GliderParams p = regularised();
  test::RandomPoints rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d v(rng.uniform(p.flow_scale, 0.5), rng.uniform(-0.2, 0.2), rng.uniform(-0.3, 0.3));
    const FlowAngles plain = flow_angles(v);
    const FlowFrame f = regularised_flow(v, p.flow_scale);
    REQUIRE(f.alpha == plain.alpha);
    REQUIRE(f.beta == plain.beta);
    REQUIRE(f.speed == plain.speed);
    // The rotation is R_BV(alpha, beta): orthonormal, first column v / V.
    REQUIRE((f.body_from_flow.col(0) - v / plain.speed).norm() < 1e-14);
    REQUIRE((f.body_from_flow.transpose() * f.body_from_flow - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  }
}

TEST_CASE("regularised flow: well defined at zero, sideslip and reversed flow", "[glider][flow]") {
  const GliderParams p = regularised();
  // Pure sideslip: no in-plane flow, so no angle of attack, and beta close to 90 deg.
  const FlowFrame side = regularised_flow(Eigen::Vector3d(0.0, 0.2, 0.0), p.flow_scale);
  CHECK(side.alpha == 0.0);
  CHECK(side.beta > 1.5);
  CHECK(side.beta < std::numbers::pi / 2);
  // Reversed flow: the mirror image of the forward angle, the same on both sides of the cut.
  const double a_plus = regularised_flow(Eigen::Vector3d(-0.2, 0.0, 1e-9), p.flow_scale).alpha;
  const double a_minus = regularised_flow(Eigen::Vector3d(-0.2, 0.0, -1e-9), p.flow_scale).alpha;
  CHECK(std::abs(a_plus - a_minus) < 1e-7);
  CHECK(regularised_flow(Eigen::Vector3d(-0.2, 0.0, 0.05), p.flow_scale).alpha ==
        Approx(flow_angles(Eigen::Vector3d(0.2, 0.0, 0.05)).alpha).epsilon(1e-14));
  // Drag still opposes the flow: the frame's first column is along v.
  for (const Eigen::Vector3d& v : kSingularPoints) {
    if (v.norm() == 0.0) continue;
    const FlowFrame f = regularised_flow(v, p.flow_scale);
    INFO("v = " << v.transpose());
    CHECK(f.body_from_flow.col(0).normalized().dot(v.normalized()) == Approx(1.0).epsilon(1e-12));
    CHECK(std::isfinite(f.alpha));
    CHECK(std::isfinite(f.beta));
  }
}

TEST_CASE("hydrodynamics: value and derivative continuous through the singular points", "[glider][flow]") {
  // Crossing each point over 2e-6 m/s: with the regularisation the accelerations change at a
  // bounded rate (a Lipschitz constant, large at speed: about q_S / flow_scale) and their
  // Jacobian by a tiny fraction of itself. With the regularisation off (the plain atan2
  // model) the same crossings jump: the check sees the discontinuity.
  const double d = 1e-6;
  const GliderParams p = regularised();
  const GliderParams plain;
  for (const Eigen::Vector3d& v0 : kSingularPoints) {
    const Jumps j = jumps_across(p, v0, d);
    const double slope = jacobian(p, v0, 1e-8).norm();
    INFO("v0 = " << v0.transpose() << ": rate " << j.value << ", |J| " << slope << ", Jacobian jump " << j.jacobian);
    CHECK(j.value < 1e4);
    CHECK(j.value <= 2.0 * slope + 1e-9);
    CHECK(j.jacobian <= 1e-3 * slope + 1e-6);
    if (v0.x() <= 0.0 && v0.norm() > 0.0) {
      const double plain_rate = jumps_across(plain, v0, d).value;
      INFO("the plain model's rate " << plain_rate);
      CHECK(plain_rate > 1e5);
    }
  }
}

TEST_CASE("CVODE integrates a stall into a tail slide and a roll-over", "[glider][flow]") {
  const GliderParams p = regularised();
  SECTION("stall: nose up 80 deg, heavy, slow: the glider stops and slides back tail first") {
    GliderState s;
    s.rotation = rotation_from_euler(0.0, 80.0 * std::numbers::pi / 180.0, 0.0);
    s.velocity = Eigen::Vector3d(0.05, 0.0, 0.0);
    const Passage pass = integrate(p, s, Eigen::Vector3d(0.1, 0.0, 0.4), 30.0);
    INFO("reversed samples " << pass.reversed_samples << ", cut crossings " << pass.reversed_cut_crossings);
    CHECK(pass.finite);
    CHECK(pass.reversed_samples > 10);  // it went through v1 = 0 into reversed flow
  }
  SECTION("pure sideslip and the reversed-flow cut: heavy, level, moving sideways") {
    // Gravity drives v3 from -0.01 m/s through 0: with v1 = 0 through pure sideslip
    // (v1 = v3 = 0), with v1 = -0.05 m/s across the reversed-flow cut.
    for (const double v1 : {0.0, -0.002, -0.05}) {
      GliderState s;
      s.velocity = Eigen::Vector3d(v1, 0.15, -0.01);
      const Passage pass = integrate(p, s, Eigen::Vector3d(0.1, 0.0, 0.3), 20.0);
      INFO("v1 = " << v1 << ": least |(v1, v3)| / V " << pass.least_in_plane_fraction << ", cut crossings "
                   << pass.reversed_cut_crossings);
      CHECK(pass.finite);
      if (v1 > -0.01) CHECK(pass.least_in_plane_fraction < 0.15);  // sampled every 0.05 s
      if (v1 < -0.01) CHECK(pass.reversed_cut_crossings > 0);
    }
  }
  SECTION("roll-over: slow and sinking, spun about its axis past 180 deg of roll") {
    GliderState s;
    s.velocity = Eigen::Vector3d(0.01, 0.0, 0.1);
    s.rate = Eigen::Vector3d(4.0, 0.0, 0.0);
    const Passage pass = integrate(p, s, Eigen::Vector3d(0.1, 0.0, 0.0), 20.0);
    INFO("least |(v1, v3)| / V " << pass.least_in_plane_fraction << ", least r33 " << pass.least_r33);
    CHECK(pass.finite);
    CHECK(pass.least_r33 < -0.5);  // upside down: rolled over
  }
}
