#pragma once
// The gliding robotic fish's parameters (Set A, docs/model/glider.md, "Parameters"), its start
// and its measurement noise, each with its keys declared once for the reader, the writer and
// the reference. SI units, angles in rad.

#include <array>
#include <numbers>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// The glider's bounds, shared by its keys: a vehicle of at most tonnes and metres.
namespace glider_bounds {
inline constexpr KeyRange kMass = KeyRange::positive.at_most(1e4, "kg: a vehicle of ten tonnes at most");
inline constexpr KeyRange kInertia = KeyRange::positive.at_most(1e6, "kg m^2: ten tonnes at ten metres");
inline constexpr KeyRange kCoefficient =
    KeyRange::within(1e3, "a hydrodynamic coefficient; Set A's are below 20 in magnitude, and the forces grow with it");
}  // namespace glider_bounds

// Gliding robotic fish, parameter Set A and input box (docs/model/glider.md, "Parameters").
struct GliderParams {
  double g = 9.8, rho = 1000.0;
  std::array<double, 3> mass{3.88, 9.9, 5.32};     // m1, m2, m3: rigid + added mass, kg
  double movable_mass = 0.8;                       // m_bar, kg
  double offset_mass = 3.7;                        // m_w, kg
  double offset_mass_z = 0.0015;                   // r_w3, m below the CB
  std::array<double, 3> inertia{0.8, 0.05, 0.08};  // J1, J2, J3, kg m^2
  std::array<double, 3> rate_damping{0.0, 0.0, 0.0};  // dJ1..dJ3, N m s
  double area = 0.012;                             // S, m^2
  double cd0 = 0.45, cd_alpha = 17.59, cd_delta = 1.0;
  double cfs_beta = -2.0, cfs_delta = 1.5;
  double cl0 = 0.075, cl_alpha = 19.58;
  bool lift_cos_alpha = false;                     // the later code's L cos(alpha) tweak
  double cm0 = 0.0076, cmp_alpha = 0.57;
  double cmr_beta = -0.3, cmy_beta = 5.0, cmy_delta = -0.2;
  std::array<double, 3> kq{-0.1, -0.5, -0.1};      // rate damping inside q_S, m s / rad
  // m/s: below this forward speed v1 the flow angles are regularised, smooth through stall,
  // pure sideslip and reversed flow (docs/model/glider.md, "Zero and reversed flow"); 0 = off,
  // the plain atan2 model. Off by default: on, it changes the barrier cases' statistics beyond
  // the golden policy (docs/results/glider-regularisation.md); 0.01 is the tested value.
  double flow_scale = 0.0;
  // Input box: |m0| <= 0.1 kg, |r_p1| <= 0.02 m, |delta| <= 45 deg.
  double m0_max = 0.1, rp1_max = 0.02, delta_max = std::numbers::pi / 4.0;

  // Optional actuator dynamics (docs/model/glider.md, "Inputs and actuators"); off by default, when the
  // inputs act directly (ideal actuators, zero-order hold). When on, each actual input x_a
  // (m0, r_p1, delta) follows its command c through the same first-order servo with a rate
  // limit, x_a' = sat_{+-rate}(gain (c - x_a)). For the tail that is exactly the group's servo
  // delta' = sat_{+-60 deg/s}(9 (delta_c - delta)). For the pump and the movable mass only a
  // slew limit is assumed (no source gives one); the same fast servo (time constant 1/gain = 0.11 s,
  // short beside the 25 s a full pump swing takes) makes them a slew limit that settles
  // smoothly instead of chattering about the command.
  struct GliderActuators {
    bool slew_limits = false;
    double pump_rate = 0.008;                       // kg/s, |m0'| limit
    double mass_rate = 0.005;                       // m/s, |r_p1'| limit (5 mm/s)
    double tail_rate = std::numbers::pi / 3.0;      // rad/s, |delta'| limit (60 deg/s)
    double gain = 9.0;                              // 1/s, servo gain of all three
    bool operator==(const GliderActuators&) const = default;
  } actuators;

  // Member by member (the settled-glide cache, vehicles/glider/settled_glide_cache.hpp, keys on it).
  bool operator==(const GliderParams&) const = default;
};

template <class Keys>
void declare_keys(Keys& keys, GliderParams::GliderActuators& p) {
  keys.boolean("slew_limits", p.slew_limits, "true: add the actuator states m0_act, rp1_act, delta_act (not measured; they "
               "start at the trim inputs); false: ideal actuators, the inputs act at once");
  keys.real("pump_rate", p.pump_rate, KeyRange::positive.at_most(1e3, "kg/s: the pump fills a tonne a second at most"),
            "kg/s", "bound on |m0'|, the pump's slew rate; a full 0.2 kg swing in 25 s");
  keys.real("mass_rate", p.mass_rate, KeyRange::positive.at_most(100.0, "m/s: the movable mass moves inside the hull"),
            "m/s", "bound on |r_p1'|, the movable mass's slew rate; 5 mm/s");
  keys.real("tail_rate", p.tail_rate, KeyRange::positive.at_most(1e3, "rad/s: 160 turns a second"), "rad/s",
            "bound on |delta'|, the tail servo's rate; pi/3 = 60 deg/s");
  keys.real("gain", p.gain,
            KeyRange::positive.at_most(1e4, "1/s: a servo time constant of 0.1 ms, which CVODE's steps must resolve"),
            "1/s", "servo gain of all three, a' = sat_{+-rate}(gain (c - a)); 9 is the tail servo's");
}

template <class Keys>
void declare_keys(Keys& keys, GliderParams& p) {
  using namespace glider_bounds;
  keys.real("g", p.g, KeyRange::positive.at_most(100.0, "m/s^2: ten times Earth's"), "m/s^2", "gravitational acceleration");
  keys.real("rho", p.rho, KeyRange::positive.at_most(1e5, "kg/m^3: seven times mercury's"), "kg/m^3",
            "water density; fresh water");
  keys.reals("mass", p.mass, kMass, "kg", "[m1, m2, m3]: rigid plus added mass along the body axes");
  keys.real("movable_mass", p.movable_mass, kMass, "kg", "m_bar: the internal mass moved along x1 by u2");
  keys.real("offset_mass", p.offset_mass, kMass, "kg",
            "m_w: the fixed point mass below the centre of buoyancy, for bottom-heaviness");
  keys.real("offset_mass_z", p.offset_mass_z, KeyRange::within(10.0, "m: the offset mass sits in the hull"), "m",
            "r_w3: how far m_w sits below the centre of buoyancy");
  keys.reals("inertia", p.inertia, kInertia, "kg m^2", "[J1, J2, J3]: rigid plus added inertia about the body axes");
  keys.reals("rate_damping", p.rate_damping, KeyRange::non_negative.at_most(1e6, "N m s: as the inertia, per second"),
             "N m s", "[dJ1, dJ2, dJ3]: extra linear damping of the body rates");
  keys.real("area", p.area, KeyRange::positive.at_most(1e3, "m^2: a wing of 30 m by 30 m"), "m^2",
            "S: reference area of the hydrodynamic forces, q_S = rho V^2 S / 2");
  keys.real("cd0", p.cd0, kCoefficient, "-", "C_D0, drag at zero attack (alpha attack, beta sideslip, delta tail angle, in rad)");
  keys.real("cd_alpha", p.cd_alpha, kCoefficient, "1/rad^2", "C_D^alpha: drag grows with alpha^2");
  keys.real("cd_delta", p.cd_delta, kCoefficient, "1/rad^2", "C_D^delta: drag grows with delta^2");
  keys.real("cfs_beta", p.cfs_beta, kCoefficient, "1/rad", "C_FS^beta: side force per unit sideslip");
  keys.real("cfs_delta", p.cfs_delta, kCoefficient, "1/rad", "C_FS^delta: side force per unit tail angle");
  keys.real("cl0", p.cl0, kCoefficient, "-", "C_L0, lift at zero attack");
  keys.real("cl_alpha", p.cl_alpha, kCoefficient, "1/rad", "C_L^alpha: lift slope");
  keys.boolean("lift_cos_alpha", p.lift_cos_alpha, "true: lift times cos(alpha), the later MSU code's tweak; false: the plain lift");
  keys.real("cm0", p.cm0, kCoefficient, "m", "C_M0: pitch moment at zero attack");
  keys.real("cmp_alpha", p.cmp_alpha, kCoefficient, "m/rad",
            "C_MP^alpha: pitch moment per unit attack (positive: destabilising by itself)");
  keys.real("cmr_beta", p.cmr_beta, kCoefficient, "m/rad", "C_MR^beta: roll moment per unit sideslip");
  keys.real("cmy_beta", p.cmy_beta, kCoefficient, "m/rad", "C_MY^beta: yaw moment per unit sideslip");
  keys.real("cmy_delta", p.cmy_delta, kCoefficient, "m/rad", "C_MY^delta: yaw moment per unit tail angle");
  keys.reals("kq", p.kq, kCoefficient, "m s/rad", "[K_q1, K_q2, K_q3]: rate damping, multiplying omega_i inside q_S");
  keys.real("flow_scale", p.flow_scale, KeyRange::non_negative.at_most(10.0, "m/s: beyond the glider's speeds it regularises every flow"),
            "m/s", "below this forward speed the flow angles are regularised, smooth through stall and reversed flow; 0: off");
  keys.real("m0_max", p.m0_max, KeyRange::positive.at_most(1e3, "kg: a tonne of net buoyancy"), "kg",
            "bound on |u1| = |m0|, the net buoyancy (positive: heavy, sinking)");
  keys.real("rp1_max", p.rp1_max, KeyRange::positive.at_most(10.0, "m: the movable mass moves inside the hull"), "m",
            "bound on |u2| = |r_p1|, the movable mass's position along x1 from the centre of buoyancy");
  keys.real("delta_max", p.delta_max,
            KeyRange::positive.at_most(std::numbers::pi / 2.0, "rad: a tail turned beyond 90 deg points forward"), "rad",
            "bound on |u3| = |delta|, the tail angle; pi/4 = 45 deg");
  keys.section("actuators",
               "actuator dynamics (docs/model/glider.md, \"Inputs and actuators\"); off: the inputs act at once",
               [&](auto& a) { declare_keys(a, p.actuators); });
}

// Glider start: depth and the constant inputs of the steady glide it starts in
// (docs/model/glider.md, "Steady glides"); horizontal position and heading come from
// InitialConditions. The trim inputs' bounds are the input box's (a cross-key check).
struct GliderInitial {
  double depth = 1.0;      // m
  double trim_m0 = 0.03;   // kg
  double trim_rp1 = 0.005; // m
};

template <class Keys>
void declare_keys(Keys& keys, GliderInitial& p) {
  keys.real("depth", p.depth, KeyRange::non_negative.at_most(1.1e4, "m: deeper than the deepest ocean"), "m",
            "the glider's depth z");
  keys.real("trim_m0", p.trim_m0, KeyRange::within(1e3, "kg: as vehicle.m0_max"), "kg",
            "net buoyancy of the steady glide the glider starts in; nonzero, |trim_m0| <= vehicle.m0_max");
  keys.real("trim_rp1", p.trim_rp1, KeyRange::within(10.0, "m: as vehicle.rp1_max"), "m",
            "movable mass position of that glide (with 0.03 kg: V 0.22 m/s, pitch -25.4 deg); |trim_rp1| <= vehicle.rp1_max");
}

// Glider measurement noise (docs/model/settings.md, "Glider"): range; depth; roll, pitch, yaw;
// body velocities; body rates.
struct GliderNoiseParams {
  double range_std = 0.2, depth_std = 0.01, attitude_std = 0.01, velocity_std = 0.005, rate_std = 0.005;
};

template <class Keys>
void declare_keys(Keys& keys, GliderNoiseParams& p) {
  constexpr KeyRange metres = KeyRange::non_negative.at_most(1e4, "m: noise beyond the run's distances");
  constexpr KeyRange radians = KeyRange::non_negative.at_most(10.0, "rad: beyond it the noise wraps the circle");
  constexpr KeyRange rates = KeyRange::non_negative.at_most(100.0, "a hundred times the glider's speeds and rates");
  keys.real("range_std", p.range_std, metres, "m", "std of the range, the 3D distance to the target");
  keys.real("depth_std", p.depth_std, metres, "m", "std of the depth z");
  keys.real("attitude_std", p.attitude_std, radians, "rad", "std of each of roll, pitch and yaw");
  keys.real("velocity_std", p.velocity_std, rates, "m/s", "std of each body velocity v1, v2, v3");
  keys.real("rate_std", p.rate_std, rates, "rad/s", "std of each body rate omega1, omega2, omega3");
}

}  // namespace obs_track
