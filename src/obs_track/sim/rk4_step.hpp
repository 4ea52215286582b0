#pragma once
// One classical Runge-Kutta step of an OdeSystem, for the places that roll a plant forward
// outside CVODE on a fixed step (the glider's braking measurement, the contract tests' motion
// along the plant): short horizons where a fixed step of known accuracy is what is wanted.

#include <Eigen/Core>

#include "obs_track/math/ode_system.hpp"

namespace obs_track {

// Scratch vectors of the system's size, reused across steps (no allocation per step).
struct Rk4Workspace {
  explicit Rk4Workspace(Eigen::Index n) : k1(n), k2(n), k3(n), k4(n), y(n) {}
  Eigen::VectorXd k1, k2, k3, k4, y;
};

// x(t) -> x(t + h) in place.
inline void rk4_step(const OdeSystem& system, double t, double h, Eigen::VectorXd& x, Rk4Workspace& w) {
  system.rhs(t, x.data(), w.k1.data());
  w.y = x + 0.5 * h * w.k1;
  system.rhs(t + 0.5 * h, w.y.data(), w.k2.data());
  w.y = x + 0.5 * h * w.k2;
  system.rhs(t + 0.5 * h, w.y.data(), w.k3.data());
  w.y = x + h * w.k3;
  system.rhs(t + h, w.y.data(), w.k4.data());
  x += h / 6.0 * (w.k1 + 2 * w.k2 + 2 * w.k3 + w.k4);
}

}  // namespace obs_track
