#pragma once
// The one place that talks to SUNDIALS. One CVODE instance per run; re-initialised at every
// sample (CVodeReInit), because the zero-order-hold input jumps there and a multistep method
// must not carry history across the jump. Every return flag is checked.

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>

#include "obs_track/sim/integrator_params.hpp"
#include "obs_track/math/ode_system.hpp"

namespace obs_track {

// A failed integration: a typed error for the run, carrying where it happened: the time and,
// when CVODE got that far, the state it had reached (empty: the state at the segment's start).
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double t, Eigen::VectorXd state = {})
      : std::runtime_error(what), t_(t), state_(std::move(state)) {}
  double time() const { return t_; }
  const Eigen::VectorXd& state() const { return state_; }

 private:
  double t_;
  Eigen::VectorXd state_;
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long events = 0;
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& system, const IntegratorParams& params);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates x from t0 to t1 with the system's current (held) input. Throws IntegrationError.
  void advance(double t0, double t1, Eigen::VectorXd& x);

  const IntegratorStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  IntegratorStats stats_;
};

}  // namespace obs_track
