#pragma once
// The controller chain: a nominal tracking controller, then a safety filter that changes its
// command as little as needed (paper Eq. 17).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/math/halfspace_box_qp.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {

struct JointTracker;  // control/joint_solve.hpp

// How an optimising nominal controller's solve ended at a sample (recorded in every row).
enum class SolverStatus {
  none,            // the controller does not iterate (closed form, a law)
  converged,       // NLopt stopped on its tolerance
  max_evaluations, // stopped at max_evaluations: the best point so far is used
  roundoff,        // stopped by round-off: the best point so far is used
  failed,          // NLopt failed: the warm start (admissible) is used instead
};

const char* to_string(SolverStatus);

struct SolverReport {
  SolverStatus status = SolverStatus::none;
  int evaluations = 0;  // objective evaluations (each with its gradient)
  int code = 0;         // NLopt's nlopt_result of the solve reported (negative: an error); 0 without one
};

class NominalController {
 public:
  virtual ~NominalController() = default;
  virtual const char* name() const = 0;
  virtual Eigen::VectorXd command(const Feedback& feedback, const InputBox& box) = 0;
  // The solve behind the last command.
  virtual SolverReport last_solve() const { return {}; }
  // How far the vehicle is from what the last command aimed at, judged on the true relative
  // state `truth` (a pursuit law's path error); NaN for a controller without such a reference.
  virtual double tracking_error(const Feedback& /*truth*/) const { return std::numeric_limits<double>::quiet_NaN(); }
  // A team's coordination (sim/team_coordination.hpp) of controllers that follow a path
  // parameter: its value at the next command (none for a controller without one), and a
  // correction to its desired rate for the next command on (omega_i = omega + v_c,i). The schema
  // lets a team coordinate only the controllers that have one.
  virtual std::optional<double> path_parameter() const { return std::nullopt; }
  // The path parameter's rate at this sample (what a hearer extrapolates it by).
  virtual std::optional<double> path_rate() const { return std::nullopt; }
  virtual void set_rate_correction(double /*correction*/) {}
};

// What the filter did at a sample; the status is recorded in every timeseries row.
enum class FilterStatus {
  off,         // no filter configured: u = u_nom
  inactive,    // constraint satisfied by u_nom (within the box)
  active,      // u changed to satisfy dB/dt + alpha(B) >= 0
  infeasible,  // no admissible input satisfies it: best effort applied, step counted
};

const char* to_string(FilterStatus);

// One barrier's part in a filtered step (control/barrier.hpp): its value h at the filter's
// state, the residual of its condition at the applied input (>= 0 when it holds), the slack a
// soft barrier used (0 for hard ones), whether its row was in the QP's active set, and whether
// its condition was met at the applied input (residual >= 0 up to the solver's tolerance): false
// when the filter gave it up on an infeasible step, or a soft barrier used its slack.
struct BarrierReport {
  double value = 0.0;
  double residual = 0.0;
  double slack = 0.0;
  bool active = false;
  bool met = true;
};

struct FilterResult {
  Eigen::VectorXd u;
  FilterStatus status = FilterStatus::off;
  double barrier = 0.0;   // B at the filter's state (the first barrier's value)
  double residual = 0.0;  // dB/dt + alpha(B) at the applied input (>= 0 unless infeasible)
  std::vector<BarrierReport> barriers;  // one per barrier_names() entry, in that order
  // The size of the constraint's terms (|Lf B| + alpha(B) + |Lg B u|, or the like): the run's
  // health check judges a negative residual relative to it, as rounding scales with it.
  double residual_scale = 1.0;
  // With several barriers, the smallest residual / scale over the hard ones (0 when all are
  // soft): what the health check judges instead, since a soft barrier's residual is negative by
  // design whenever it uses its slack. Unset: residual / residual_scale.
  std::optional<double> hard_relative_residual;
  // How the filter's iterative solve ended at this sample: none where every solve was exact
  // (the QPs), else the worst of its SLSQP polishes (failed or roundoff: that point was not used,
  // the filter fell back to a checked one), with NLopt's code and the evaluations summed.
  SolverReport solve;
};

class SafetyFilter {
 public:
  virtual ~SafetyFilter() = default;
  virtual const char* name() const = 0;
  virtual FilterResult filter(const Feedback& feedback, const InputBox& box,
                              const Eigen::VectorXd& u_nominal) = 0;
  // filter() into a result the caller keeps from step to step: its vectors keep their storage,
  // so a filter that overrides this (the CBF filter's affine QPs) allocates nothing per step.
  // Every field of `out` is set as filter() would set a fresh result.
  virtual void filter_into(const Feedback& feedback, const InputBox& box, const Eigen::VectorXd& u_nominal,
                           FilterResult& out) {
    out = filter(feedback, box, u_nominal);
  }
  // The barriers it reports on, in FilterResult::barriers order (none by default).
  virtual std::vector<std::string> barrier_names() const { return {}; }
  // The safety barriers' bounds on the true distance: the largest of the lower bounds
  // (safety_distance) and the least of the upper ones (safety_max_distance), NaN without one;
  // and the least of their values h at the given feedback (NaN without a safety barrier). The
  // closed loop evaluates the latter on the true state, for the run's statistics only.
  virtual double safety_distance() const { return std::numeric_limits<double>::quiet_NaN(); }
  virtual double safety_max_distance() const { return std::numeric_limits<double>::quiet_NaN(); }
  virtual double safety_value(const Feedback& /*feedback*/) const { return std::numeric_limits<double>::quiet_NaN(); }
  // safety_value at the feedback of the last filter() call, from the conditions that call
  // already evaluated (no second evaluation in the loop).
  virtual double last_safety_value() const { return std::numeric_limits<double>::quiet_NaN(); }
  // The last filter() call's problem as a team's joint solve takes it (control/joint_solve.hpp),
  // with `u` the input that call chose; false for a filter that has none (the default).
  virtual bool joint_part(const Feedback& /*feedback*/, const InputBox& /*box*/, const Eigen::VectorXd& /*u_nominal*/,
                          const Eigen::VectorXd& /*u*/, JointTracker& /*out*/) const {
    return false;
  }
};

// The pass-through filter for the "no CBF" cases; it still reports B for the record.
class NoFilter final : public SafetyFilter {
 public:
  const char* name() const override { return "none"; }
  FilterResult filter(const Feedback&, const InputBox& box, const Eigen::VectorXd& u_nominal) override {
    FilterResult r;
    r.u = u_nominal.cwiseMax(box.lower).cwiseMin(box.upper);
    return r;
  }
};

}  // namespace obs_track
