#pragma once
// A position estimator in the closed loop. It runs in every case (state feedback too), so
// that the estimation error is reported for all four columns of the tables.

#include <Eigen/Core>

#include "obs_track/estimation/covariance_model.hpp"
#include "obs_track/estimation/kalman.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/vehicles/vehicle.hpp"

#include <memory>
#include <string>
#include <vector>

namespace obs_track {

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Measurement update at a sample with the (noisy) measurement vector.
  virtual void update(const Eigen::VectorXd& measurement) = 0;
  // Prediction over one sample with the applied input, target motion known.
  virtual void predict(const Eigen::VectorXd& u, double dt, const TargetState& now,
                       const TargetState& next) = 0;
  virtual const Belief& belief() const = 0;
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
};

}  // namespace obs_track
