#pragma once
// The interface between a vehicle and everything that drives it. A vehicle knows its
// dynamics (as a plant for the integrator), its measurements, its input limits and its
// observability pieces; the closed loop and the controllers know only this interface.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/math/ode_system.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/vehicles/backup_model.hpp"
#include "obs_track/vehicles/relative_motion.hpp"

namespace obs_track {

struct InputBox {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

// What a controller sees at a sample: the vehicle's controller-side state (relative position
// from the truth or the estimate, the rest from measurements) and the target's known motion.
// The other trackers of a team as a tracker's controllers see them at a sample (docs/model/teams.md,
// "Barriers over the team"): their horizontal positions and velocities, absolute; under output
// feedback as they share them (their own navigation: the truth for a tracker that knows its
// position, the communicated target plus its estimate for one that estimates it), under state
// feedback the truth. Empty for a tracker alone.
struct TeamView {
  std::vector<Eigen::Vector2d> positions, velocities;
};

struct Feedback {
  double t = 0.0;
  Eigen::VectorXd state;
  TargetState target;
  // The estimator's covariance after this sample's update, in its own state's coordinates
  // (for barriers on the estimation error; empty where no estimator is involved).
  Eigen::MatrixXd covariance;
  // The team's other trackers (the team barriers'); null for a tracker alone.
  const TeamView* team = nullptr;
};

// Horizontal relative position and velocity (tracker minus target): tau_e and V_r of Eq. 13.
struct RelativeKinematics {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

// A plant: the vehicle's true dynamics with the input held over a sample.
class Plant : public OdeSystem {
 public:
  virtual void hold(const Eigen::VectorXd& u) = 0;
  // For a plant that integrates a rotation matrix (the glider): max |R^T R - I| at the last
  // segment end, before it was projected back onto SO(3), i.e. the drift one sample of
  // integration caused. 0 for a plant without one. The run's health check records its maximum.
  virtual double rotation_drift() const { return 0.0; }
};

class Vehicle {
 public:
  virtual ~Vehicle() = default;

  virtual const char* name() const = 0;
  virtual std::vector<std::string> state_names() const = 0;  // plant state, absolute position
  virtual std::vector<std::string> input_names() const = 0;
  virtual std::vector<std::string> measurement_names() const = 0;
  // Which measurement is the range to the target (its name is "range"): the loop's true range
  // and the range-only scores read it there. Declared by every vehicle, not assumed first.
  virtual Eigen::Index range_measurement() const = 0;

  virtual std::unique_ptr<Plant> make_plant() const = 0;

  // Noise-free measurement of the true plant state.
  virtual Eigen::VectorXd measure(const Eigen::VectorXd& x, const TargetState& target) const = 0;
  virtual RelativeKinematics relative(const Eigen::VectorXd& x, const TargetState& target) const = 0;
  // The vehicle's true depth (m, down): 0 for one on the surface or in the plane. With a target at
  // its own horizontal position and depth 0 its range is |depth| (the vehicle contract checks it);
  // a team's ranges between trackers read it (sim/tracker_ranging.hpp).
  virtual double depth(const Eigen::VectorXd& /*x*/) const { return 0.0; }

  // The controller-side state: the given relative position with everything else measured.
  virtual Eigen::VectorXd feedback_state(const Eigen::Vector2d& relative_position,
                                         const Eigen::VectorXd& measurement) const = 0;
  // Input limits at this sample (may depend on the state, e.g. speed rows).
  virtual InputBox input_box(const Feedback& feedback, double dt) const = 0;

  // The relative motion at the feedback state, exact in the input held over the sample
  // (relative_motion.hpp): what every barrier is written against.
  virtual RelativeMotion relative_motion(const Feedback& feedback) const = 0;
  // A second, quasi-steady model of the same motion that a vehicle may offer: the horizontal
  // relative acceleration of the steady turn the input commands, psi' = turn_gain V_h (the
  // vehicle's course law, 1/m), rather than the force of this instant. A model, not the plant's
  // derivative; `det_op` with `input: turn_rate` asks for it. Default: none.
  virtual std::optional<RelativeMotion> steady_turn_motion(const Feedback& /*feedback*/, double /*turn_gain*/) const {
    return std::nullopt;
  }

  // a_b, m/s^2: the deceleration the vehicle can apply to its closing speed on the target at
  // this feedback, what the stopping_distance barrier budgets (its stopping distance is
  // v_c^2 / (2 a_b); docs/model/barriers.md, "Stopping distance"). Default: none (that barrier
  // then refuses the vehicle with a clear error).
  virtual std::optional<double> braking_deceleration(const Feedback& /*feedback*/) const { return std::nullopt; }
  // The vehicle's own model with the backup law at this feedback, for the backup_set barrier's
  // rollouts (vehicles/backup_model.hpp). Default: none (that barrier then refuses the vehicle
  // with a clear error).
  virtual std::unique_ptr<BackupModel> backup_model(const Feedback& /*feedback*/, BackupLaw /*law*/) const {
    return nullptr;
  }

  // The inverse condition number of the vehicle's full observability matrix (unicycle: Eq. 19).
  // Quantities derived from the true state that a user wants in the timeseries but the state
  // does not show directly (the glider's Euler angles, speed, angle of attack). Default: none.
  virtual std::vector<std::string> derived_names() const { return {}; }
  virtual Eigen::VectorXd derived(const Eigen::VectorXd& /*x*/) const { return {}; }

  virtual double full_observability_inverse_condition(const Eigen::VectorXd& x,
                                                      const TargetState& target,
                                                      const Eigen::VectorXd& u) const = 0;
};

}  // namespace obs_track
