#pragma once
// A position estimator in the closed loop. It runs in every case (state feedback too), so
// that the estimation error is reported for all four columns of the tables.

#include <Eigen/Core>

#include "obs_track/estimation/covariance_model.hpp"
#include "obs_track/estimation/kalman.hpp"
#include "obs_track/estimation/teammate_range.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/vehicles/vehicle.hpp"

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace obs_track {

// What a sample delivers to an estimator beside its measurement vector.
struct MeasurementContext {
  // Whether the range channel carries a reading at this sample (the ranging schedule and link,
  // sim/range_link.hpp), and the robust update's gate and Huber threshold
  // (estimation/kalman.hpp, measurement_update).
  RangeUpdate range;
  // The tracker's own horizontal position and velocity, and its depth minus the target's: what
  // an estimator of the target (estimation.unknown: target) takes as known, as a tracker with a
  // surface fix or a good navigation filter knows them. Unused by the trackers' own EKFs.
  Eigen::Vector2d own_position = Eigen::Vector2d::Zero();
  Eigen::Vector2d own_velocity = Eigen::Vector2d::Zero();
  double depth_difference = 0.0;
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Measurement update at a sample with the (noisy) measurement vector.
  virtual void update(const Eigen::VectorXd& measurement, const MeasurementContext& context) = 0;
  // The same with every channel fresh (tests and the trackers' own EKFs of the paper's setting).
  void update(const Eigen::VectorXd& measurement) { update(measurement, MeasurementContext{}); }
  // Prediction over one sample with the applied input, target motion known.
  virtual void predict(const Eigen::VectorXd& u, double dt, const TargetState& now,
                       const TargetState& next) = 0;
  virtual const Belief& belief() const = 0;
  // Replaces the belief with one of the same size: a team's fused estimate (sim/team_loop.hpp).
  // Only an estimator whose state is the target's, the same for every tracker, can take one; the
  // schema fuses no other (the default refuses).
  virtual void replace_belief(const Belief& /*belief*/) {
    throw std::logic_error("replace_belief: this estimator's state is its own tracker's and cannot be fused");
  }
  // An update with a range to a teammate (estimation/teammate_range_update.hpp): only an
  // estimator of the tracker's own position takes one; the schema gives no other (the default
  // refuses).
  virtual UpdateReport update_teammate_range(const TeammateRange& /*range*/) {
    throw std::logic_error("update_teammate_range: this estimator knows its tracker's position");
  }
  // The estimated horizontal position relative to the target.
  virtual Eigen::Vector2d relative_position() const = 0;
  // Its covariance: the contract is that the state starts with the relative position, so the
  // belief's top-left 2 x 2 block (the block every score and barrier reads from Feedback).
  Eigen::Matrix2d relative_position_covariance() const { return belief().covariance.topLeftCorner<2, 2>(); }
  // The estimated relative position and velocity (for the observability score on the estimate).
  virtual RelativeKinematics relative_kinematics(const TargetState& target) const = 0;
  virtual std::vector<std::string> state_names() const = 0;
  // The controller-side state (Feedback::state, the vehicle's layout) under output feedback,
  // from this sample's measurement: by default the vehicle's own, from the estimated relative
  // position and the measured rest (Vehicle::feedback_state). An estimator that estimates more
  // of that state than the position (a velocity, say) overrides it to put its estimate there,
  // so that what it estimates reaches the controllers and the filter.
  virtual Eigen::VectorXd controller_state(const Vehicle& vehicle, const Eigen::VectorXd& measurement) const {
    return vehicle.feedback_state(relative_position(), measurement);
  }
  // How its covariance evolves between samples at sample time dt, for the `covariance`
  // barrier (covariance_model.hpp); none by default (the barrier then refuses to be built).
  virtual std::shared_ptr<const CovarianceModel> covariance_model(double /*dt*/) const { return nullptr; }

  // The target the controllers see under output feedback: the communicated one (the paper's
  // problem, by default), or an estimator of the target's own estimate of it.
  virtual TargetState controller_target(const TargetState& communicated) const { return communicated; }
  // The last update's normalised innovation squared and its degrees of freedom (0: no update).
  virtual UpdateReport last_update() const { return {}; }
  // A copy of its whole state, and the return to one (the re-processing of a late range,
  // sim/measurement_history.hpp): `snapshot` is a clone() of an estimator of the same type.
  virtual std::unique_ptr<Estimator> clone() const = 0;
  virtual void restore(const Estimator& snapshot) = 0;
  // The estimate minus the truth of the estimator's whole state, where the estimator can name
  // its true value from the plant's state and the target (an estimator of the target: its
  // position and velocity first, then what else it estimates); none otherwise. NEES reads it
  // whole, the target-localization error its first four components.
  virtual std::optional<Eigen::VectorXd> state_error(const Vehicle& /*vehicle*/, const Eigen::VectorXd& /*x*/,
                                                     const TargetState& /*target*/) const {
    return std::nullopt;
  }
};

// clone() and restore() of an estimator whose copy is its whole state.
template <class Derived>
class CopyableEstimator : public Estimator {
 public:
  std::unique_ptr<Estimator> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
  void restore(const Estimator& snapshot) override {
    static_cast<Derived&>(*this) = dynamic_cast<const Derived&>(snapshot);
  }
};

}  // namespace obs_track
