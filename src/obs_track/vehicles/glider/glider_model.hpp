#pragma once
// The gliding robotic fish of docs/model/glider.md: the "decoupled" Leonard-Graver/Zhang model with
// parameter Set A. Free functions over plain values, so that the plant, the EKF, the
// backstepping controller and the observability barrier all use the same equations.
//
// Frames: inertial z down; body x1 forward, x2 starboard, x3 down; R maps body to inertial.
// Inputs: u = [m0 (net buoyancy, kg), r_p1 (movable mass position, m), delta (tail, rad)].

#include <Eigen/Core>

#include "obs_track/vehicles/glider/glider_params.hpp"

namespace obs_track {

struct GliderInput {
  double m0 = 0.0;
  double rp1 = 0.0;
  double delta = 0.0;
};

// Plant state layout (18 numbers): position b = [x, y, z] (0-2), R row-major (3-11),
// body velocity v (12-14), body rate omega (15-17).
inline constexpr int kGliderStateSize = 18;

struct GliderState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // body frame, m/s
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();      // body frame, rad/s
};

GliderState unpack_glider_state(const double* x);
void pack_glider_state(const GliderState& s, double* x);

// Optional actuator states (GliderParams::actuators; docs/model/glider.md, "Inputs and actuators").
// With slew limits on, the plant state has 21 numbers: the 18 above, then the actual inputs m0
// (18), r_p1 (19) and delta (20), which the dynamics use; the held inputs are their commands.
inline constexpr int kGliderActuatorOffset = kGliderStateSize;
inline constexpr int kGliderStateSizeWithActuators = kGliderStateSize + 3;

// 18, or 21 when p.actuators.slew_limits is on.
int glider_state_size(const GliderParams& p);

GliderInput unpack_glider_actuators(const double* x);  // reads x[18..20]
void pack_glider_actuators(const GliderInput& a, double* x);  // writes x[18..20]

// The first-order servo with a rate limit of every actuator: x_a' = sat_{+-rate}(gain (c - x_a)).
double actuator_servo_rate(double gain, double rate_limit, double command, double actual);
// The three of them: pump (m0, pump_rate), movable mass (r_p1, mass_rate), tail (delta, tail_rate).
GliderInput actuator_derivative(const GliderParams::GliderActuators& a, const GliderInput& command,
                                const GliderInput& actual);

// R = Rz(yaw) Ry(pitch) Rx(roll) (ZYX; docs/model/glider.md, "Frames and state"), and back (valid
// for |pitch| < 90 deg).
Eigen::Matrix3d rotation_from_euler(double roll, double pitch, double yaw);
Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R);  // [roll, pitch, yaw]

// The nearest rotation matrix (polar decomposition by SVD): removes integration drift.
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& R);

// Speed, angle of attack and sideslip of a body velocity (docs/model/glider.md, "Hydrodynamics";
// beta = 0 at V = 0).
struct FlowAngles {
  double speed = 0.0, alpha = 0.0, beta = 0.0;
};
FlowAngles flow_angles(const Eigen::Vector3d& v);

// The angles and flow-to-body rotation the hydrodynamics use: the plain ones of flow_angles and
// R_BV for forward flow (v1 >= scale), and below that smooth through stall, pure sideslip
// (v1 = v3 = 0) and reversed flow (docs/model/glider.md, "Zero and reversed flow"); `scale` is
// GliderParams::flow_scale, m/s; 0 gives the plain ones everywhere.
struct FlowFrame {
  double speed = 0.0, alpha = 0.0, beta = 0.0;
  Eigen::Matrix3d body_from_flow = Eigen::Matrix3d::Identity();
};
FlowFrame regularised_flow(const Eigen::Vector3d& v, double scale);

// Body-frame accelerations: M v' = (M v) x w + m0 g R^T k + F_hyd and
// J w' = (J w) x w + (M v) x v + T_hyd + m_w g r_w x R^T k + m_bar g r_p x R^T k - D_J w
// (docs/model/glider.md, "Equations of motion", quasi-static tail, lift -L along z_V). The
// dynamic (swimming) tail term ("Tail terms"), driven by the tail rate, is omitted even with the
// actuator states on: its constants are unpublished (and it vanishes while delta is held).
struct GliderAccelerations {
  Eigen::Vector3d v_dot;
  Eigen::Vector3d omega_dot;
};
GliderAccelerations glider_accelerations(const GliderParams& p, const Eigen::Matrix3d& R, const Eigen::Vector3d& v,
                                         const Eigen::Vector3d& omega, const GliderInput& u);

// The full state derivative in the packed layout: b' = R v, R' = R hat(omega), then the above.
void glider_derivative(const GliderParams& p, const double* x, const GliderInput& u, double* xdot);

// The steady motion reached from the given constant inputs (docs/model/glider.md,
// "Steady glides"): integrates from a level start at 0.1 m/s forward for `settle_time` seconds
// and returns the final state (position and heading are whatever they became). Used for
// initial conditions and tests.
GliderState settle_glider(const GliderParams& p, const GliderInput& u, double settle_time = 300.0);

}  // namespace obs_track
