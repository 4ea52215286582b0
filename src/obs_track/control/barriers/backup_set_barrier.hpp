#pragma once
// A minimum range kept by a backup controller (issue 17; the "backup CBF" of the safety-filter
// literature): from the filter's state, roll the vehicle's own model forward under a fixed
// backup law (vehicles/backup_model.hpp: brake to rest, or turn away) for `horizon` seconds,
// and require the whole rolled-out path, continued beyond the horizon, to keep the distance:
//
//   h_b(x) = min( min_k r_k, r_tail ) - d,
//
// r_k the 3D range at the rollout's nodes t + k step (k = 0..N, N = horizon / step; node 0 is
// the range now), the target predicted with its known velocity and acceleration held over the
// horizon; at an interior least node, the vertex of the parabola through it and its neighbours
// (the closest approach between nodes). r_tail is the terminal set: beyond the horizon the relative velocity is held (the
// vehicle at rest under `brake`, the target at its velocity at the horizon), so the least range
// over the infinite tail is closed-form, the closest approach of a straight line. A vehicle at
// rest with a target at constant velocity stays on that line: the set is invariant, and h_b >= 0
// says the backup law, started now, keeps the distance for all time (under the prediction).
//
// Condition: first order in the filter's form, h_b' + gain h_b >= 0 with
//   h_b' = dh_b/dx . f(x, u) + dh_b/dv_ta . a_ta,
// f the model's derivative with u held over the next sample. dh_b/dx . f is a directional
// derivative of the rollout's minimum, taken at the minimising node (h_b is piecewise smooth:
// the least node changes where two tie), by central differences of whole rollouts, one pair per
// direction: f(x, 0) with the target's motion (the drift), each input's column of f (the gain),
// and for an input f is quadratic in (the glider's tail) its second difference (a diagonal
// curvature). Since f is exactly affine (quadratic) in those inputs, the condition's input
// dependence is exact up to the differences' error, and the CbfFilter takes it as any other row:
// one exact QP for the unicycle and the AUV, the curved solve for the glider.
//
// Why it holds whenever it can be held: along the backup law itself the rollout from the next
// state is the tail of the one from this state, so h_b does not decrease (up to the rollout's
// step and the prediction's error): where h_b >= 0, the backup input meets the condition, and
// the QP is feasible.
//
// As min_range: the condition keeps d + buffer (+ k sigma of the EKF's position under output
// feedback); the reported value is the unbuffered h_b, in metres.

#include "obs_track/control/barrier.hpp"
#include "obs_track/vehicles/backup_model.hpp"

namespace obs_track {

struct BackupSetSettings {
  double distance = 0.3;         // d, m
  double buffer = 0.03;          // m, in the condition only
  double estimate_sigmas = 0.0;  // k
  double gain = 1.0;             // 1/s
  double horizon = 4.0;          // s
  double step = 0.1;             // s, the rollout's RK4 step (the backup law held over each)
  BackupLaw law = BackupLaw::brake;
};

class BackupSetBarrier final : public Barrier {
 public:
  BackupSetBarrier(const BackupSetSettings& settings, BarrierSoftness softness);
  const char* name() const override { return "backup_set"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  bool safety() const override { return true; }
  double safety_distance() const override { return s_.distance; }

  // The least range (m) of the rollout from the vehicle's model state x with the target's
  // velocity v_ta and acceleration a_ta (3D, z = 0), at its nodes 0..N and (last) the tail.
  void ranges(const BackupModel& model, const Eigen::VectorXd& x, const Eigen::Vector3d& v_ta,
              const Eigen::Vector3d& a_ta, std::vector<double>& out) const;
  int nodes() const { return steps_; }

 private:
  BackupSetSettings s_;
  int steps_;
};

}  // namespace obs_track
