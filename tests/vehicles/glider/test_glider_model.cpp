// The gliding robotic fish model (docs/model/glider.md): steady glides and spirals of Set A against
// the reference table of "Steady glides", the "Input-affine structure" against finite differences,
// the attitude parametrisation, and the plant under CVODE keeping R on SO(3).

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "obs_track/vehicles/glider/glider_part.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/settled_glide_cache.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The steady-motion quantities of the "Steady glides" table, from a settled state.
struct SteadyMotion {
  double speed, pitch, roll, alpha, glide_path, depth_rate, horizontal_speed, turn_rate, radius;
};

SteadyMotion steady_motion(const GliderState& s) {
  const FlowAngles f = flow_angles(s.velocity);
  const Eigen::Vector3d e = euler_from_rotation(s.rotation);
  const Eigen::Vector3d b_dot = s.rotation * s.velocity;
  SteadyMotion m;
  m.speed = f.speed;
  m.roll = e[0];
  m.pitch = e[1];
  m.alpha = f.alpha;
  m.glide_path = e[1] - f.alpha;  // valid at zero roll and sideslip, as in the table
  m.depth_rate = b_dot.z();
  m.horizontal_speed = std::hypot(b_dot.x(), b_dot.y());
  // psi_dot from the Euler kinematics (docs/model/glider.md, "Equations of motion", third row).
  m.turn_rate = (std::sin(e[0]) * s.rate.y() + std::cos(e[0]) * s.rate.z()) / std::cos(e[1]);
  m.radius = m.turn_rate != 0.0 ? m.horizontal_speed / std::abs(m.turn_rate) : INFINITY;
  return m;
}

// |ours - ref| within `rel` of |ref|, or within `abs_floor` (for the table's rounding).
bool near(double ours, double ref, double rel, double abs_floor = 0.0) {
  return std::abs(ours - ref) <= std::max(rel * std::abs(ref), abs_floor);
}

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

struct RandomGlider {
  Eigen::Matrix3d R;
  Eigen::Vector3d v, omega;
  GliderInput u;
};

RandomGlider random_glider(test::RandomPoints& rng) {
  RandomGlider g;
  g.R = rotation_from_euler(rng.uniform(-0.6, 0.6), rng.uniform(-1.1, 1.1), rng.uniform(-3.1, 3.1));
  g.v = Eigen::Vector3d(rng.uniform(0.05, 0.4), rng.uniform(-0.05, 0.05), rng.uniform(-0.08, 0.08));
  g.omega = Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
  g.u = {rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78)};
  return g;
}

// A full state around the random attitude and motion, at a random position (drawn after them).
GliderState random_state(test::RandomPoints& rng, const RandomGlider& g) {
  GliderState s;
  s.position = Eigen::Vector3d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 5));
  s.rotation = g.R;
  s.velocity = g.v;
  s.rate = g.omega;
  return s;
}

double orthonormality_error(const Eigen::VectorXd& x) {
  const Eigen::Matrix3d R = unpack_glider_state(x.data()).rotation;
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
}

double determinant_error(const Eigen::VectorXd& x) {
  return std::abs(unpack_glider_state(x.data()).rotation.determinant() - 1.0);
}

// The glider plant without its end-of-sample re-orthonormalisation.
class RawGliderPlant final : public Plant {
 public:
  explicit RawGliderPlant(std::unique_ptr<Plant> inner) : inner_(std::move(inner)) {}
  int size() const override { return inner_->size(); }
  void hold(const Eigen::VectorXd& u) override { inner_->hold(u); }
  void rhs(double t, const double* x, double* xdot) const override { inner_->rhs(t, x, xdot); }

 private:
  std::unique_ptr<Plant> inner_;
};

Eigen::VectorXd packed(const GliderState& s) {
  Eigen::VectorXd x(kGliderStateSize);
  pack_glider_state(s, x.data());
  return x;
}

// The 21-number state of the plant with slew limits: the body state, then the actual inputs.
Eigen::VectorXd packed(const GliderState& s, const GliderInput& actual) {
  Eigen::VectorXd x(kGliderStateSizeWithActuators);
  pack_glider_state(s, x.data());
  pack_glider_actuators(actual, x.data());
  return x;
}

GliderParams with_slew_limits() {
  GliderParams p;
  p.actuators.slew_limits = true;
  return p;
}

// The tail sine used by the long runs: the trim glide of docs/model/glider.md, "Steady glides",
// row 2 with a 20 deg,
// 60 s tail oscillation and a small movable-mass wobble.
Eigen::Vector3d varying_input(double t) {
  return Eigen::Vector3d(0.03, 0.005 + 0.002 * std::sin(2.0 * std::numbers::pi * t / 90.0),
                         20.0 * kDeg * std::sin(2.0 * std::numbers::pi * t / 60.0));
}

}  // namespace

TEST_CASE("steady glides of Set A match the reference table", "[glider]") {
  struct Row {
    double m0, rp1;                                      // kg, m
    double speed, pitch_deg, alpha_deg, path_deg, z_dot, v_h;  // reference values
  };
  const Row rows[] = {
      {+0.03, 0.0025, 0.13, -7.7, 8.0, -15.8, 0.035, 0.12},   //
      {+0.03, 0.005, 0.22, -25.4, 2.5, -27.9, 0.10, 0.19},    //
      {+0.03, 0.010, 0.29, -49.0, 0.9, -50.0, 0.22, 0.19},    //
      {+0.03, 0.015, 0.31, -61.5, 0.5, -62.0, 0.27, 0.15},    //
      {-0.03, -0.005, 0.23, 28.0, -2.6, 30.6, -0.115, 0.20},  //
      {+0.05, 0.010, 0.36, -44.6, 1.1, -45.7, 0.26, 0.25},    //
      {+0.01, 0.005, 0.14, -32.5, 1.8, -34.3, 0.08, 0.12},
  };
  const GliderParams p;
  for (const Row& r : rows) {
    const SteadyMotion m = steady_motion(settle_glider(p, {r.m0, r.rp1, 0.0}, 300.0));
    INFO("m0 = " << r.m0 << " kg, rp1 = " << r.rp1 * 1e3 << " mm: V = " << m.speed << ", theta = "
                 << m.pitch / kDeg << " deg, alpha = " << m.alpha / kDeg << " deg, path = " << m.glide_path / kDeg
                 << " deg, z' = " << m.depth_rate << ", v_h = " << m.horizontal_speed);
    CHECK(near(m.speed, r.speed, 0.05));
    CHECK(near(m.pitch / kDeg, r.pitch_deg, 0.05));
    CHECK(near(m.alpha / kDeg, r.alpha_deg, 0.05, 0.1));
    CHECK(near(m.glide_path / kDeg, r.path_deg, 0.05));
    CHECK(near(m.depth_rate, r.z_dot, 0.05));
    CHECK(near(m.horizontal_speed, r.v_h, 0.05));
    // A straight glide: no roll, no turn.
    CHECK(std::abs(m.roll) < 1e-9);
    CHECK(std::abs(m.turn_rate) < 1e-9);
  }
}

TEST_CASE("zero movable-mass offset stalls into a slow high-alpha fall", "[glider]") {
  const SteadyMotion m = steady_motion(settle_glider(GliderParams{}, {0.03, 0.0, 0.0}, 300.0));
  INFO("V = " << m.speed << ", alpha = " << m.alpha / kDeg << " deg");
  CHECK(near(m.speed, 0.05, 0.05));
  CHECK(near(m.alpha / kDeg, 45.0, 0.05));
}

TEST_CASE("tail spirals of Set A match the reference figures", "[glider]") {
  struct Row {
    double delta_deg, turn_rate, radius;
    double roll_deg, pitch_deg;  // NaN where the table gives none
  };
  const double none = std::nan("");
  const Row rows[] = {
      {10.0, 0.074, 2.6, none, none},
      {20.0, 0.149, 1.2, -5.6, none},
      {40.0, 0.37, 0.34, -28.0, -56.0},
  };
  const GliderParams p;
  for (const Row& r : rows) {
    const SteadyMotion m = steady_motion(settle_glider(p, {0.03, 0.005, r.delta_deg * kDeg}, 300.0));
    INFO("delta = " << r.delta_deg << " deg: psi' = " << m.turn_rate << " rad/s, radius = " << m.radius
                    << " m, roll = " << m.roll / kDeg << " deg, pitch = " << m.pitch / kDeg << " deg");
    CHECK(near(m.turn_rate, r.turn_rate, 0.05));
    CHECK(near(m.radius, r.radius, 0.05));
    if (!std::isnan(r.roll_deg)) CHECK(near(m.roll / kDeg, r.roll_deg, 0.05));
    if (!std::isnan(r.pitch_deg)) CHECK(near(m.pitch / kDeg, r.pitch_deg, 0.05));
  }
}

TEST_CASE("positive tail turns right (psi' > 0), mirror-symmetric", "[glider]") {
  const GliderParams p;
  for (double delta_deg : {10.0, 20.0}) {
    const SteadyMotion right = steady_motion(settle_glider(p, {0.03, 0.005, delta_deg * kDeg}, 200.0));
    const SteadyMotion left = steady_motion(settle_glider(p, {0.03, 0.005, -delta_deg * kDeg}, 200.0));
    CHECK(right.turn_rate > 0.0);
    CHECK(left.turn_rate < 0.0);
    CHECK(left.turn_rate == Approx(-right.turn_rate).epsilon(1e-9));
    CHECK(left.roll == Approx(-right.roll).epsilon(1e-9));
    CHECK(left.pitch == Approx(right.pitch).epsilon(1e-9));
  }
}

TEST_CASE("input-affine structure of Eq. 21 against finite differences", "[glider]") {
  const GliderParams p;
  test::RandomPoints rng(21);
  const Eigen::Vector3d m(p.mass[0], p.mass[1], p.mass[2]);
  const double J1 = p.inertia[0], J2 = p.inertia[1], J3 = p.inertia[2];
  for (int trial = 0; trial < 200; ++trial) {
    const RandomGlider g = random_glider(rng);
    const Eigen::Vector3d r3 = g.R.row(2).transpose();
    auto acc = [&](GliderInput u) { return glider_accelerations(p, g.R, g.v, g.omega, u); };
    auto shifted = [&](double GliderInput::*field, double h) {
      GliderInput u = g.u;
      u.*field += h;
      return acc(u);
    };
    // The model is affine in m0 and r_p1 and quadratic in delta, so central differences are
    // exact up to rounding; the steps only need to keep rounding small.
    const double h_m0 = 1e-3, h_rp = 1e-4, h_d = 1e-3;

    const GliderAccelerations mp = shifted(&GliderInput::m0, h_m0), mm = shifted(&GliderInput::m0, -h_m0);
    const Eigen::Vector3d dv_dm0 = (mp.v_dot - mm.v_dot) / (2.0 * h_m0);
    const Eigen::Vector3d dw_dm0 = (mp.omega_dot - mm.omega_dot) / (2.0 * h_m0);
    for (int i = 0; i < 3; ++i) REQUIRE(dv_dm0[i] == Approx(p.g * r3[i] / m[i]).margin(1e-9));
    REQUIRE(dw_dm0.norm() == Approx(0.0).margin(1e-12));  // m0 sits at the CB: no moment

    const GliderAccelerations rp = shifted(&GliderInput::rp1, h_rp), rm = shifted(&GliderInput::rp1, -h_rp);
    const Eigen::Vector3d dv_drp = (rp.v_dot - rm.v_dot) / (2.0 * h_rp);
    const Eigen::Vector3d dw_drp = (rp.omega_dot - rm.omega_dot) / (2.0 * h_rp);
    REQUIRE(dv_drp.norm() == Approx(0.0).margin(1e-12));  // the movable mass adds no force
    REQUIRE(dw_drp.x() == Approx(0.0).margin(1e-9));
    REQUIRE(dw_drp.y() == Approx(-p.movable_mass * p.g * r3.z() / J2).epsilon(1e-7));
    // +m_bar g / J3, not the -m_bar g / J2 that paper Eq. (21) prints (docs/model/glider.md,
    // "Input-affine structure").
    REQUIRE(dw_drp.z() == Approx(p.movable_mass * p.g * r3.y() / J3).margin(1e-7));

    // delta: linear and quadratic in v', linear in w1' and w3', absent from w2'.
    const GliderAccelerations dp = shifted(&GliderInput::delta, h_d), dm = shifted(&GliderInput::delta, -h_d);
    const GliderAccelerations d0 = acc(g.u);
    const Eigen::Vector3d dw_dd = (dp.omega_dot - dm.omega_dot) / (2.0 * h_d);
    REQUIRE(dw_dd.y() == Approx(0.0).margin(1e-9));
    const FlowAngles f = flow_angles(g.v);
    const double qs = 0.5 * p.rho * f.speed * f.speed * p.area;
    const double ca = std::cos(f.alpha), sa = std::sin(f.alpha), cb = std::cos(f.beta), sb = std::sin(f.beta);
    REQUIRE(dw_dd.x() == Approx(-qs * p.cmy_delta * sa / J1).margin(1e-9));
    REQUIRE(dw_dd.z() == Approx(qs * p.cmy_delta * ca / J3).margin(1e-9));
    const Eigen::Vector3d c1(ca * cb, sb, sa * cb), c2(-ca * sb, cb, -sa * sb);
    const Eigen::Vector3d f_v2 = qs * p.cfs_delta * c2.cwiseQuotient(m);
    const Eigen::Vector3d f_v3 = -qs * p.cd_delta * c1.cwiseQuotient(m);
    const Eigen::Vector3d dv_dd = (dp.v_dot - dm.v_dot) / (2.0 * h_d);
    const Eigen::Vector3d d2v_dd2 = (dp.v_dot - 2.0 * d0.v_dot + dm.v_dot) / (h_d * h_d);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(dv_dd[i] == Approx(f_v2[i] + 2.0 * f_v3[i] * g.u.delta).margin(1e-8));
      REQUIRE(d2v_dd2[i] == Approx(2.0 * f_v3[i]).margin(1e-5));
    }
  }
}

TEST_CASE("hydrodynamic force: drag along -v, lift normal to v in the x1-x3 plane", "[glider]") {
  // With w = 0 and m0 = 0, M v' is F_hyd alone. Its component along v is -D and, at beta = 0
  // and delta = 0, the rest is lift -L z_V = L [s_alpha, 0, -c_alpha] (R_BV with c_alpha in
  // (3,3): the c_beta typo would make these columns non-orthogonal).
  const GliderParams p;
  test::RandomPoints rng(5);
  const Eigen::Vector3d m(p.mass[0], p.mass[1], p.mass[2]);
  for (int trial = 0; trial < 50; ++trial) {
    const double V = rng.uniform(0.05, 0.4), alpha = rng.uniform(-0.3, 0.3);
    const Eigen::Vector3d v = V * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
    const Eigen::Matrix3d R = rotation_from_euler(rng.uniform(-0.5, 0.5), rng.uniform(-1.0, 1.0), rng.uniform(-3, 3));
    const GliderAccelerations a = glider_accelerations(p, R, v, Eigen::Vector3d::Zero(), {0.0, 0.0, 0.0});
    const Eigen::Vector3d force = m.cwiseProduct(a.v_dot);
    const double qs = 0.5 * p.rho * V * V * p.area;
    const double drag = qs * (p.cd0 + p.cd_alpha * alpha * alpha);
    const double lift = qs * (p.cl0 + p.cl_alpha * alpha);
    REQUIRE(force.dot(v / V) == Approx(-drag).epsilon(1e-12));
    const Eigen::Vector3d lift_dir(std::sin(alpha), 0.0, -std::cos(alpha));
    REQUIRE(force.dot(lift_dir) == Approx(lift).epsilon(1e-12));
    REQUIRE(force.y() == Approx(0.0).margin(1e-15));
  }
}

TEST_CASE("glider at rest, level and trimmed is an equilibrium (V -> 0 guard)", "[glider]") {
  const GliderParams p;
  const GliderAccelerations a =
      glider_accelerations(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {});
  CHECK(a.v_dot.norm() == 0.0);
  CHECK(a.omega_dot.norm() == 0.0);
  const FlowAngles f = flow_angles(Eigen::Vector3d::Zero());
  CHECK(f.speed == 0.0);
  CHECK(f.alpha == 0.0);
  CHECK(f.beta == 0.0);
  // Heavy at rest: sinks straight down, no moment.
  const GliderAccelerations h = glider_accelerations(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                                     Eigen::Vector3d::Zero(), {0.05, 0.0, 0.3});
  CHECK(h.v_dot.z() == Approx(0.05 * p.g / p.mass[2]));
  CHECK(h.v_dot.head<2>().norm() == 0.0);
  CHECK(h.omega_dot.norm() == 0.0);
}

TEST_CASE("glider_derivative: kinematics and packing", "[glider]") {
  const GliderParams p;
  test::RandomPoints rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    const RandomGlider g = random_glider(rng);
    const GliderState s = random_state(rng, g);
    const Eigen::VectorXd x = packed(s);
    REQUIRE(x[3 + 3 * 1 + 2] == g.R(1, 2));  // row-major R
    Eigen::VectorXd xdot(kGliderStateSize);
    glider_derivative(p, x.data(), g.u, xdot.data());
    const GliderState d = unpack_glider_state(xdot.data());
    REQUIRE((d.position - g.R * g.v).norm() < 1e-15);
    // R' = R hat(w): central difference of R exp(hat(w) t) at t = 0 (Rodrigues).
    auto R_at = [&](double t) {
      const double angle = g.omega.norm() * t;
      const Eigen::Matrix3d K = hat(g.omega.normalized());
      return Eigen::Matrix3d(g.R * (Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1 - std::cos(angle)) * K * K));
    };
    const double h = 1e-5;
    REQUIRE((d.rotation - (R_at(h) - R_at(-h)) / (2 * h)).norm() < 1e-9);
    // ...and the Euler-angle kinematics of docs/model/glider.md, "Equations of motion", along the same arc.
    const Eigen::Vector3d e = euler_from_rotation(g.R);
    const double sf = std::sin(e[0]), cf = std::cos(e[0]), tt = std::tan(e[1]), ct = std::cos(e[1]);
    Eigen::Matrix3d Sw;
    Sw << 1.0, sf * tt, cf * tt, 0.0, cf, -sf, 0.0, sf / ct, cf / ct;
    const Eigen::Vector3d euler_rate = (euler_from_rotation(R_at(h)) - euler_from_rotation(R_at(-h))) / (2 * h);
    REQUIRE((euler_rate - Sw * g.omega).norm() < 1e-8);
    const GliderAccelerations a = glider_accelerations(p, g.R, g.v, g.omega, g.u);
    REQUIRE(d.velocity == a.v_dot);
    REQUIRE(d.rate == a.omega_dot);
  }
}

TEST_CASE("Euler angles round trip and the third row of R", "[glider]") {
  test::RandomPoints rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    const double roll = rng.uniform(-3.1, 3.1), pitch = rng.uniform(-1.55, 1.55), yaw = rng.uniform(-3.1, 3.1);
    const Eigen::Matrix3d R = rotation_from_euler(roll, pitch, yaw);
    // The ZYX product Rz Ry Rx itself, not a reordered helper.
    const Eigen::Matrix3d product = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
    REQUIRE((R - product).norm() < 1e-14);
    const Eigen::Vector3d e = euler_from_rotation(R);
    REQUIRE(e[0] == Approx(roll).margin(1e-9));
    REQUIRE(e[1] == Approx(pitch).margin(1e-9));
    REQUIRE(e[2] == Approx(yaw).margin(1e-9));
    const double st = std::sin(pitch), ct = std::cos(pitch), sf = std::sin(roll), cf = std::cos(roll);
    REQUIRE((R.row(2) - Eigen::RowVector3d(-st, ct * sf, ct * cf)).norm() < 1e-15);
  }
}

TEST_CASE("orthonormalize projects onto SO(3)", "[glider]") {
  test::RandomPoints rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d R = rotation_from_euler(rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3));
    Eigen::Matrix3d noisy = R;
    for (int i = 0; i < 9; ++i) noisy.data()[i] += rng.uniform(-1e-6, 1e-6);
    const Eigen::Matrix3d Q = orthonormalize(noisy);
    REQUIRE((Q.transpose() * Q - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    REQUIRE(Q.determinant() == Approx(1.0).epsilon(1e-14));
    REQUIRE((Q - R).norm() < 1e-5);
    REQUIRE((orthonormalize(R) - R).norm() < 1e-14);  // a rotation is its own projection
  }
}

TEST_CASE("R stays orthonormal over a 250 s CVODE run with varying inputs", "[glider]") {
  const GliderParams p;
  const Glider vehicle(p);
  const GliderState trim = settle_glider(p, {0.03, 0.005, 0.0}, 150.0);
  const double dt = 0.2;
  const int samples = 1250;

  auto run = [&](Plant& plant, bool require) {
    CvodeIntegrator integrator(plant, IntegratorParams{});
    Eigen::VectorXd x = packed(trim);
    double worst_orth = 0.0, worst_det = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double t = k * dt;
      plant.hold(varying_input(t));
      integrator.advance(t, t + dt, x);
      worst_orth = std::max(worst_orth, orthonormality_error(x));
      worst_det = std::max(worst_det, determinant_error(x));
      if (require) {
        REQUIRE(orthonormality_error(x) < 1e-9);
        REQUIRE(determinant_error(x) < 1e-9);
      }
    }
    return std::make_pair(worst_orth, worst_det);
  };

  auto plant = vehicle.make_plant();
  const auto [orth, det] = run(*plant, true);
  CHECK(orth < 1e-14);  // projected after every sample

  // Informational: without the projection the drift is the integration error's.
  RawGliderPlant raw(vehicle.make_plant());
  const auto [raw_orth, raw_det] = run(raw, false);
  // Measured with the default tolerances (Adams, 1e-9 / 1e-11): about 1.2e-7 and 9e-8.
  if (raw_orth > 1e-6 || raw_det > 1e-6)
    WARN("without end_segment: max ||R^T R - I|| = " << raw_orth << ", max |det R - 1| = " << raw_det);
}

TEST_CASE("glider vehicle interface: layouts, relative kinematics, box, observability", "[glider]") {
  const GliderParams p;
  const Glider vehicle(p);
  CHECK(std::string(vehicle.name()) == "glider");
  CHECK(vehicle.state_names().size() == static_cast<std::size_t>(kGliderStateSize));
  CHECK(vehicle.input_names() == std::vector<std::string>{"m0", "rp1", "delta"});
  CHECK(vehicle.measurement_names().size() == static_cast<std::size_t>(GliderMeasurementIndex::size));
  CHECK(vehicle.measurement_names()[GliderMeasurementIndex::pitch] == "pitch");
  CHECK(vehicle.measurement_names()[GliderMeasurementIndex::w3] == "w3");
  CHECK(vehicle.state_names()[12] == "v1");

  GliderState s;
  s.position = Eigen::Vector3d(4.0, -1.0, 3.0);
  s.rotation = rotation_from_euler(0.1, -0.4, 0.7);
  s.velocity = Eigen::Vector3d(0.2, 0.01, 0.02);
  s.rate = Eigen::Vector3d(0.01, -0.02, 0.05);
  const Eigen::VectorXd x = packed(s);
  TargetState target;
  target.position = Eigen::Vector2d(1.0, 3.0);
  target.velocity = Eigen::Vector2d(0.05, -0.02);
  target.acceleration = Eigen::Vector2d::Zero();
  target.depth = 1.0;

  const Eigen::VectorXd y = vehicle.measure(x, target);
  REQUIRE(y.size() == GliderMeasurementIndex::size);
  CHECK(y[GliderMeasurementIndex::range] == Approx(std::sqrt(9.0 + 16.0 + 4.0)));
  CHECK(y[GliderMeasurementIndex::depth] == 3.0);
  CHECK(y[GliderMeasurementIndex::roll] == Approx(0.1));
  CHECK(y[GliderMeasurementIndex::pitch] == Approx(-0.4));
  CHECK(y[GliderMeasurementIndex::yaw] == Approx(0.7));
  CHECK(y[GliderMeasurementIndex::v2] == 0.01);
  CHECK(y[GliderMeasurementIndex::w3] == 0.05);

  const RelativeKinematics k = vehicle.relative(x, target);
  CHECK((k.position - Eigen::Vector2d(3.0, -4.0)).norm() < 1e-15);
  const Eigen::Vector3d b_dot = s.rotation * s.velocity;
  CHECK((k.velocity - (b_dot.head<2>() - target.velocity)).norm() < 1e-15);

  const Eigen::VectorXd fb = vehicle.feedback_state(Eigen::Vector2d(2.5, -3.5), y);
  REQUIRE(fb.size() == GliderFeedbackIndex::size);
  CHECK(fb[GliderFeedbackIndex::x_r] == 2.5);
  CHECK(fb[GliderFeedbackIndex::y_r] == -3.5);
  CHECK(fb[GliderFeedbackIndex::depth] == 3.0);
  CHECK(fb[GliderFeedbackIndex::pitch] == y[GliderMeasurementIndex::pitch]);
  CHECK(fb[GliderFeedbackIndex::yaw] == y[GliderMeasurementIndex::yaw]);
  CHECK(fb[GliderFeedbackIndex::v1] == y[GliderMeasurementIndex::v1]);
  CHECK(fb[GliderFeedbackIndex::w3] == y[GliderMeasurementIndex::w3]);

  const InputBox box = vehicle.input_box(Feedback{0.0, fb, target}, 0.2);
  CHECK(box.upper == Eigen::Vector3d(0.1, 0.02, std::numbers::pi / 4.0));
  CHECK(box.lower == -box.upper);

  // O_p of Eq. (22) loses rank when the relative velocity is along the line of sight.
  const double ic = vehicle.full_observability_inverse_condition(x, target, Eigen::Vector3d::Zero());
  CHECK(ic > 0.0);
  CHECK(ic <= 1.0);
  TargetState chased = target;
  chased.velocity = b_dot.head<2>() + 0.1 * k.position;  // closing straight in
  CHECK(vehicle.full_observability_inverse_condition(x, chased, Eigen::Vector3d::Zero()) < 1e-12);
}

TEST_CASE("glider plant under CVODE reproduces the RK4 steady glide", "[glider]") {
  // The plant (hold, rhs) drives the same equations as settle_glider: continuing a settled
  // glide for 20 s under CVODE stays on it.
  const GliderParams p;
  const Glider vehicle(p);
  const GliderState trim = settle_glider(p, {0.03, 0.005, 0.0}, 300.0);
  auto plant = vehicle.make_plant();
  CvodeIntegrator integrator(*plant, IntegratorParams{});
  Eigen::VectorXd x = packed(trim);
  plant->hold(Eigen::Vector3d(0.03, 0.005, 0.0));
  for (int k = 0; k < 100; ++k) integrator.advance(k * 0.2, (k + 1) * 0.2, x);
  const GliderState s = unpack_glider_state(x.data());
  CHECK((s.velocity - trim.velocity).norm() < 1e-8);
  CHECK((s.rate - trim.rate).norm() < 1e-8);
  CHECK((s.rotation - trim.rotation).norm() < 1e-8);
  CHECK((s.position - trim.position - 20.0 * trim.rotation * trim.velocity).norm() < 1e-6);
}

// --- optional actuator slew limits (GliderParams::actuators, docs/model/glider.md) ------------

TEST_CASE("actuator slew limits off by default: the plant is the 18-state one", "[glider]") {
  const GliderParams p;
  CHECK_FALSE(p.actuators.slew_limits);
  CHECK(p.actuators.pump_rate == 0.008);
  CHECK(p.actuators.mass_rate == 0.005);
  CHECK(p.actuators.tail_rate == Approx(60.0 * kDeg).epsilon(1e-15));
  CHECK(p.actuators.gain == 9.0);
  const Glider vehicle(p);
  CHECK(vehicle.make_plant()->size() == kGliderStateSize);
  CHECK(vehicle.state_size() == kGliderStateSize);
  CHECK(vehicle.state_names().size() == static_cast<std::size_t>(kGliderStateSize));
  CHECK(vehicle.state_names().back() == "w3");

  // The held input drives the dynamics directly.
  const GliderState glide = settle_glider(p, {0.03, 0.005, 0.0}, 100.0);
  const Eigen::VectorXd x = packed(glide);
  auto plant = vehicle.make_plant();
  const GliderInput u{0.05, -0.01, 0.3};
  plant->hold(Eigen::Vector3d(u.m0, u.rp1, u.delta));
  Eigen::VectorXd xdot(kGliderStateSize), expected(kGliderStateSize);
  plant->rhs(0.0, x.data(), xdot.data());
  glider_derivative(p, x.data(), u, expected.data());
  CHECK(xdot == expected);
}

TEST_CASE("actuator slew limits on: 21 states, the dynamics use the actual inputs", "[glider]") {
  const GliderParams p = with_slew_limits();
  const Glider vehicle(p);
  auto plant = vehicle.make_plant();
  REQUIRE(plant->size() == kGliderStateSizeWithActuators);
  CHECK(vehicle.state_size() == kGliderStateSizeWithActuators);
  const std::vector<std::string> names = vehicle.state_names();
  REQUIRE(names.size() == static_cast<std::size_t>(kGliderStateSizeWithActuators));
  CHECK(names[17] == "w3");
  CHECK(names[18] == "m0_act");
  CHECK(names[19] == "rp1_act");
  CHECK(names[20] == "delta_act");
  CHECK(vehicle.input_names() == std::vector<std::string>{"m0", "rp1", "delta"});

  test::RandomPoints rng(31);
  for (int trial = 0; trial < 50; ++trial) {
    const RandomGlider g = random_glider(rng);
    const GliderState s = random_state(rng, g);
    const GliderInput actual = g.u;
    const GliderInput command{rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.78, 0.78)};
    const Eigen::VectorXd x = packed(s, actual);
    plant->hold(Eigen::Vector3d(command.m0, command.rp1, command.delta));
    Eigen::VectorXd xdot(kGliderStateSizeWithActuators), body(kGliderStateSize);
    plant->rhs(0.0, x.data(), xdot.data());
    glider_derivative(p, x.data(), actual, body.data());
    REQUIRE(xdot.head<kGliderStateSize>() == body);
    const auto servo = [&](double rate, double c, double a) { return std::clamp(9.0 * (c - a), -rate, rate); };
    REQUIRE(xdot[18] == servo(0.008, command.m0, actual.m0));
    REQUIRE(xdot[19] == servo(0.005, command.rp1, actual.rp1));
    REQUIRE(xdot[20] == servo(std::numbers::pi / 3.0, command.delta, actual.delta));

    // Measurement, relative kinematics and observability ignore the actuator states.
    const Eigen::VectorXd x18 = packed(s);
    TargetState target;
    target.position = Eigen::Vector2d(1.0, -2.0);
    target.velocity = Eigen::Vector2d(0.03, 0.01);
    target.acceleration = Eigen::Vector2d::Zero();
    target.depth = 0.5;
    REQUIRE(vehicle.measure(x, target) == vehicle.measure(x18, target));
    const RelativeKinematics k21 = vehicle.relative(x, target), k18 = vehicle.relative(x18, target);
    REQUIRE(k21.position == k18.position);
    REQUIRE(k21.velocity == k18.velocity);
    REQUIRE(vehicle.full_observability_inverse_condition(x, target, Eigen::Vector3d::Zero()) ==
            vehicle.full_observability_inverse_condition(x18, target, Eigen::Vector3d::Zero()));
  }

  // end_segment re-orthonormalises R and leaves the actuator states alone.
  GliderState s;
  s.rotation = rotation_from_euler(0.1, -0.3, 0.5);
  Eigen::VectorXd x = packed(s, {0.02, 0.004, -0.2});
  x[3] += 1e-7;
  plant->end_segment(0.0, x.data());
  CHECK(orthonormality_error(x) < 1e-14);
  CHECK(x[18] == 0.02);
  CHECK(x[19] == 0.004);
  CHECK(x[20] == -0.2);
}

TEST_CASE("tail slew limit: a 30 deg step moves delta at 60 deg/s, then converges at rate 9", "[glider]") {
  const GliderParams p = with_slew_limits();
  const Glider vehicle(p);
  const GliderInput trim{0.03, 0.005, 0.0};
  auto plant = vehicle.make_plant();
  CvodeIntegrator integrator(*plant, IntegratorParams{});
  Eigen::VectorXd x = packed(settle_glider(p, trim, 150.0), trim);
  const double command = 30.0 * kDeg, rate = 60.0 * kDeg, gain = 9.0;
  plant->hold(Eigen::Vector3d(trim.m0, trim.rp1, command));
  // Saturated while gain (command - delta) > rate, i.e. until delta = command - rate / gain
  // (23.3 deg) at t_sat = 0.389 s; from there delta = command - (rate / gain) e^{-gain (t - t_sat)}.
  const double t_sat = (command - rate / gain) / rate;
  const double h = 0.02;
  bool saw_ramp = false, saw_tail = false;
  for (int k = 0; k < 150; ++k) {  // 3 s
    integrator.advance(k * h, (k + 1) * h, x);
    const double t = (k + 1) * h;
    const double expected = t <= t_sat ? rate * t : command - (rate / gain) * std::exp(-gain * (t - t_sat));
    (t <= t_sat ? saw_ramp : saw_tail) = true;
    INFO("t = " << t << " s: delta = " << x[20] / kDeg << " deg, expected " << expected / kDeg << " deg");
    REQUIRE(x[20] == Approx(expected).margin(1e-8));
    REQUIRE(x[20] <= command);
    REQUIRE(x[18] == trim.m0);
    REQUIRE(x[19] == trim.rp1);
  }
  CHECK(saw_ramp);
  CHECK(saw_tail);
  CHECK(command - x[20] < 1e-10);  // 3 s: e^{-9 * 2.6} of 6.7 deg
  // The body follows the actual tail, not the command: a right turn builds up.
  const GliderState s = unpack_glider_state(x.data());
  CHECK(s.rate.z() > 0.0);
}

TEST_CASE("pump and mass slew limits: a buoyancy step moves m0 at exactly 0.008 kg/s", "[glider]") {
  const GliderParams p = with_slew_limits();
  const Glider vehicle(p);
  const GliderInput trim{0.03, 0.005, 0.0};
  auto plant = vehicle.make_plant();
  CvodeIntegrator integrator(*plant, IntegratorParams{});
  Eigen::VectorXd x = packed(settle_glider(p, trim, 150.0), trim);
  // Dive to climb: m0 0.03 -> -0.03 kg, and the mass forward 0.005 -> 0.010 m.
  plant->hold(Eigen::Vector3d(-0.03, 0.010, 0.0));
  const double dt = 0.2;
  const double m0_sat = (0.06 - 0.008 / 9.0) / 0.008;   // 7.39 s at the slew limit
  const double rp1_sat = (0.005 - 0.005 / 9.0) / 0.005;  // 0.89 s
  for (int k = 0; k < 60; ++k) {  // 12 s
    integrator.advance(k * dt, (k + 1) * dt, x);
    const double t = (k + 1) * dt;
    INFO("t = " << t << " s: m0 = " << x[18] << " kg, rp1 = " << x[19] << " m");
    if (t <= m0_sat) {
      REQUIRE(x[18] == Approx(0.03 - 0.008 * t).margin(1e-12));
    } else {
      REQUIRE(x[18] == Approx(-0.03 + (0.008 / 9.0) * std::exp(-9.0 * (t - m0_sat))).margin(1e-9));
    }
    if (t <= rp1_sat) {
      REQUIRE(x[19] == Approx(0.005 + 0.005 * t).margin(1e-12));
    } else {
      REQUIRE(x[19] == Approx(0.010 - (0.005 / 9.0) * std::exp(-9.0 * (t - rp1_sat))).margin(1e-9));
    }
    REQUIRE(x[20] == 0.0);
  }
}

TEST_CASE("closed loop with actuator slew limits: default glider scenario, 60 s", "[glider]") {
  Scenario sc = default_scenario(VehicleKind::glider);
  spec_of<GliderPart>(sc).vehicle.actuators.slew_limits = true;
  sc.simulation.duration = 60.0;
  const LoopParts parts = build_parts(sc);
  REQUIRE(parts.initial_state.size() == kGliderStateSizeWithActuators);
  CHECK(parts.initial_state[18] == spec_of<GliderPart>(sc).initial.trim_m0);
  CHECK(parts.initial_state[19] == spec_of<GliderPart>(sc).initial.trim_rp1);
  CHECK(parts.initial_state[20] == 0.0);

  RunRecord record;
  REQUIRE_NOTHROW(record = run_closed_loop(sc));
  REQUIRE(record.samples.size() == 301);
  REQUIRE(record.labels.state_names.size() == static_cast<std::size_t>(kGliderStateSizeWithActuators));
  CHECK(record.labels.state_names.back() == "delta_act");
  const GliderParams& g = spec_of<GliderPart>(sc).vehicle;
  const Eigen::Vector3d box(g.m0_max, g.rp1_max, g.delta_max);
  const Eigen::Vector3d rates(g.actuators.pump_rate, g.actuators.mass_rate, g.actuators.tail_rate);
  for (std::size_t k = 0; k < record.samples.size(); ++k) {
    const SampleRecord& s = record.samples[k];
    REQUIRE(s.true_state.size() == kGliderStateSizeWithActuators);
    REQUIRE(s.true_state.allFinite());
    const Eigen::Vector3d actual = s.true_state.tail<3>();
    for (int i = 0; i < 3; ++i) {
      INFO("t = " << s.t << " s, actuator " << i << ": " << actual[i]);
      REQUIRE(std::abs(actual[i]) <= box[i] + 1e-9);
      if (k > 0) {
        // No faster than the slew limit over the sample.
        const Eigen::Vector3d before = record.samples[k - 1].true_state.tail<3>();
        REQUIRE(std::abs(actual[i] - before[i]) <= rates[i] * sc.simulation.dt + 1e-9);
      }
    }
  }
}

// Not run by default (hidden tag): the CVODE cost of the glider, Adams vs BDF, for choosing
// the method. Run with ./obs_track_tests "[glider-bench]" -s.
TEST_CASE("CVODE cost of the glider plant, Adams vs BDF", "[.glider-bench]") {
  const GliderParams p;
  const Glider vehicle(p);
  const GliderState level = [] {
    GliderState s;
    s.velocity = Eigen::Vector3d(0.1, 0.0, 0.0);
    return s;
  }();
  const GliderState trim = settle_glider(p, {0.03, 0.005, 0.0}, 300.0);
  enum class Inputs { constant, tail_sine, random };
  struct Case {
    const char* name;
    GliderState start;
    Inputs inputs;
  };
  const Case cases[] = {{"constant inputs from level start (transient)", level, Inputs::constant},
                        {"constant inputs from the settled glide", trim, Inputs::constant},
                        {"tail sine from the settled glide", trim, Inputs::tail_sine},
                        {"random inputs every sample, settled glide", trim, Inputs::random}};
  struct Tol {
    double rtol, atol;
  };
  const Tol tols[] = {{1e-9, 1e-11}, {1e-7, 1e-9}};
  const int samples = 1250;
  const double dt = 0.2;
  for (const Case& c : cases) {
    for (const Tol& tol : tols) {
      for (IntegratorMethod method : {IntegratorMethod::adams, IntegratorMethod::bdf}) {
        IntegratorParams ip;
        ip.method = method;
        ip.rtol = tol.rtol;
        ip.atol = tol.atol;
        double best = INFINITY;
        IntegratorStats stats;
        Eigen::VectorXd x_end;
        for (int rep = 0; rep < 5; ++rep) {
          auto plant = vehicle.make_plant();
          CvodeIntegrator integrator(*plant, ip);
          Eigen::VectorXd x = packed(c.start);
          // Like a closed loop: all three inputs jump at every sample.
          test::RandomPoints rng(17);
          auto input = [&](double t) -> Eigen::Vector3d {
            switch (c.inputs) {
              case Inputs::tail_sine: return varying_input(t);
              case Inputs::random:
                return Eigen::Vector3d(rng.uniform(0.02, 0.04), rng.uniform(0.003, 0.007), rng.uniform(-0.35, 0.35));
              case Inputs::constant: break;
            }
            return Eigen::Vector3d(0.03, 0.005, 0.0);
          };
          const auto t0 = std::chrono::steady_clock::now();
          for (int k = 0; k < samples; ++k) {
            plant->hold(input(k * dt));
            integrator.advance(k * dt, (k + 1) * dt, x);
          }
          best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          stats = integrator.stats();
          x_end = x;
        }
        std::printf("%-45s %-5s rtol %.0e atol %.0e: %7.2f ms, %6.2f steps/sample, %6.2f rhs/sample, |b_end| %.9f\n",
                    c.name, to_string(method), tol.rtol, tol.atol, best * 1e3,
                    static_cast<double>(stats.steps) / samples, static_cast<double>(stats.rhs_evaluations) / samples,
                    x_end.head<3>().norm());
      }
    }
  }
  SUCCEED();
}

TEST_CASE("the settled-glide cache returns settle_glider's own state, per parameter set", "[glider][cache]") {
  auto same = [](const GliderState& a, const GliderState& b) {
    return a.position == b.position && a.rotation == b.rotation && a.velocity == b.velocity && a.rate == b.rate;
  };
  GliderParams p;
  const GliderInput u{0.03, 0.005, 0.0};
  const GliderState direct = settle_glider(p, u, 50.0);
  CHECK(same(settled_glide(p, u, 50.0), direct));  // computed
  CHECK(same(settled_glide(p, u, 50.0), direct));  // from the cache
  // Another parameter, input or time is another glide, not the cached one.
  GliderParams heavier = p;
  heavier.movable_mass = 0.9;
  CHECK(same(settled_glide(heavier, u, 50.0), settle_glider(heavier, u, 50.0)));
  CHECK_FALSE(same(settled_glide(heavier, u, 50.0), direct));
  CHECK_FALSE(same(settled_glide(p, {0.03, 0.006, 0.0}, 50.0), direct));
  CHECK_FALSE(same(settled_glide(p, u, 40.0), direct));
}
