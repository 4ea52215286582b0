#pragma once
// A control barrier function for the CBF filter (paper Eq. 17, generalised to several
// barriers): each barrier h(x) >= 0 states its condition at the current sample as
//
//   drift + gain . u + remainder(u) >= 0,   remainder(u) = u^T curvature u / 2,
//
// where drift collects everything that does not depend on the input: the drift part of the
// derivative and the class-K term (gamma h for a first-order barrier, Eq. 17; the lower-order
// terms of an exponential CBF for a higher relative degree). gain is the affine part of the
// derivative in u, and remainder the non-affine part, exact where the vehicle's relative motion
// is not affine in u (vehicles/relative_motion.hpp): the glider's tail angle enters its
// acceleration through drag, quadratically (Eq. 22 with the model of docs/model/glider.md); an
// input that moves the relative velocity directly enters min_range's 2 ||v_r(u)||^2.
//
// A barrier is written once, against the relative motion every vehicle supplies (and the
// estimator's covariance model for `covariance`); it names no vehicle. The filter
// (control/cbf_filter.hpp) knows barriers only through this interface.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/vehicles/relative_motion.hpp"
#include "obs_track/vehicles/vehicle.hpp"

namespace obs_track {


// A vector over the inputs with its storage inside (no vehicle has more than 8 inputs): a
// condition is made at every control step for every barrier, and copying or returning it then
// allocates nothing.
using InputGain = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

struct BarrierCondition {
  double value = 0.0;  // h at the filter's state (the barrier holds when >= 0)
  double drift = 0.0;
  InputGain gain;
  Eigen::MatrixXd curvature;  // empty: the condition is affine in u

  bool affine() const { return curvature.size() == 0; }
  // The condition's left-hand side at u (>= 0 where it holds).
  double at(const Eigen::VectorXd& u) const {
    return drift + gain.dot(u) + (affine() ? 0.0 : 0.5 * u.dot(curvature * u));
  }
};

// What a barrier sees at a sample: the feedback (state, target, the estimator's covariance),
// the vehicle's relative motion there (computed once per sample by the filter) and the vehicle
// itself, for a second motion model a barrier may ask for (Vehicle::steady_turn_motion).
struct BarrierContext {
  const Feedback& feedback;
  const RelativeMotion& motion;
  const Vehicle& vehicle;
  // Inside the filter: the sample's input box and the input a linearised condition is taken
  // about (the clamped nominal; see Barrier::linearised). Null elsewhere (safety_value).
  const InputBox* box = nullptr;
  const Eigen::VectorXd* input = nullptr;
};

// A linearised condition checked at an input: its exact left-hand side there and whether that
// counts as met (the barrier's own tolerance).
struct ExactCheck {
  double residual = 0.0;
  bool met = true;
};

// What a barrier that keeps the team's trackers apart (separation) keeps: its bound and its
// look-ahead horizon, which a team's joint solve takes pair by pair (control/joint_solve.hpp).
struct PairKeeping {
  double distance = 0.0, horizon = 0.0;
};
// What the team observability barrier (team_information) keeps: its level and horizon, which a
// joint solve takes as one row over every tracker's input.
struct TeamSpread {
  double level = 0.0, horizon = 0.0;
};

class Barrier {
 public:
  virtual ~Barrier() = default;
  // The barrier's name as it appears in column names: barrier_<name>_value, ...
  virtual const char* name() const = 0;
  virtual BarrierCondition condition(const BarrierContext& context) const = 0;
  // A safety barrier (min_range, max_range) bounds the distance to the target from below or
  // above, and outranks the observability ones: when the hard barriers cannot all hold, the
  // filter gives up observability first (cbf_filter.hpp).
  virtual RangeBound range_bound() const { return RangeBound::none; }
  bool safety() const { return range_bound() != RangeBound::none; }
  // Whether the filter gives this barrier up only after the observability ones, when the hard
  // barriers cannot all hold: every safety barrier, and a safety barrier of another kind (the
  // team's separation, which bounds no distance to the target).
  virtual bool outranks_observability() const { return safety(); }
  // A safety barrier's bound on the true distance to the target, m (NaN for the others): what
  // the run's statistics compare the true range with (range_below_bound_steps for a lower bound,
  // range_above_bound_steps for an upper one).
  virtual double safety_distance() const { return std::numeric_limits<double>::quiet_NaN(); }
  const BarrierSoftness& softness() const { return softness_; }
  // h at the context's state alone (what BarrierCondition::value holds), for the statistics on
  // the true state; a barrier whose condition costs more than its value overrides it.
  virtual double value(const BarrierContext& context) const { return condition(context).value; }

  // A barrier whose condition is a linearisation of one that is not affine (nor quadratic) in u
  // (backup_set's sampled condition: h_b after holding u for a sample) says so; the filter then
  // checks the input it chose against exact(), re-linearises about it (condition_about) and, if
  // that does not meet it either, applies fallback_input() where that does better.
  virtual bool linearised() const { return false; }
  virtual ExactCheck exact(const BarrierContext& /*context*/, const Eigen::VectorXd& /*u*/) const { return {}; }
  virtual BarrierCondition condition_about(const BarrierContext& context, const Eigen::VectorXd& /*u*/) const {
    return condition(context);
  }
  // An input in the box that meets the exact condition wherever h >= 0 (the backup law's own).
  virtual Eigen::VectorXd fallback_input(const BarrierContext& /*context*/) const { return {}; }
  // A barrier between the team's trackers says what it keeps (none for the others).
  virtual std::optional<PairKeeping> pair_keeping() const { return std::nullopt; }
  virtual std::optional<TeamSpread> team_spread() const { return std::nullopt; }

 protected:
  explicit Barrier(BarrierSoftness softness) : softness_(softness) {}

 private:
  BarrierSoftness softness_;
};

using BarrierList = std::vector<std::unique_ptr<Barrier>>;

// The barriers' names in list order (a filter's barrier_names()).
inline std::vector<std::string> barrier_names(const BarrierList& barriers) {
  std::vector<std::string> names;
  for (const auto& b : barriers) names.emplace_back(b->name());
  return names;
}

}  // namespace obs_track
