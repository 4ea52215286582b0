#pragma once
// A vehicle's own model with a fixed backup law, for the backup-set barrier's rollouts
// (control/barriers/backup_set_barrier.hpp). The barrier is written once against
// this: it rolls the model forward from the feedback with the backup law, takes the least range
// to the target, and differentiates that along the model's derivative at the held input.
//
// Conventions every model keeps:
// - the state's first three numbers are the position relative to the target's position at the
//   feedback (3D; z the depth minus the target's, 0 for a planar vehicle), their derivative the
//   vehicle's inertial velocity (the barrier moves the target itself);
// - derivative() is the vehicle's dynamics, exact in the input: affine in every input but those
//   curved_inputs() names, and in those quadratic, each on its own (no products of two inputs),
//   so that f(x, 0), f(x, +-e_i) give the whole input dependence (the glider's tail enters its
//   drag quadratically; everything else in every vehicle is affine);
// - backup_input() is a fixed feedback law inside the input box, held over each rollout step.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "obs_track/vehicles/backup_law.hpp"

namespace obs_track {


class BackupModel {
 public:
  virtual ~BackupModel() = default;
  // The model's state at the feedback it was made for.
  virtual Eigen::VectorXd initial_state() const = 0;
  virtual Eigen::Index inputs() const = 0;
  // dx/dt at input u.
  virtual void derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) const = 0;
  // The backup input at x, `relative` the position relative to the target now and
  // `target_velocity` its velocity (the barrier's prediction of the target), `step` the rollout
  // step (a law that stops exactly within one).
  virtual void backup_input(const Eigen::VectorXd& x, const Eigen::Vector3d& relative,
                            const Eigen::Vector3d& target_velocity, double step, Eigen::VectorXd& u) const = 0;
  // The inputs derivative() is quadratic in (see above); the others are affine.
  virtual std::vector<Eigen::Index> curved_inputs() const { return {}; }
};

// sat(x) = clamp(x, -1, 1): the backup laws' smooth-enough switch (Lipschitz, so their rollouts
// are differentiable almost everywhere in the initial state).
inline double backup_sat(double x) { return x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x); }

}  // namespace obs_track
