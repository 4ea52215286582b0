#pragma once
// A minimum range kept by a backup controller (the "backup CBF" of the safety-filter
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
// Sampled (condition: sampled). The input is held for one sample (dt = simulation.dt, the
// zero-order hold) and the first-order condition does not see what that hold does (the
// unicycle's heading turns 0.16 rad in it; at rest under `brake` the input has no first-order
// effect on h_b at all). The sampled condition is on the rollout that holds u for dt and then
// runs the backup law: with g = least - (d + buffer + k sigma),
//
//   c(u) = (g_next(u) - g_now) / dt + gain' g_now >= 0,   gain' = min(gain, 1/dt),
//
// i.e. g_next(u) >= (1 - gain' dt) g_now (the discrete-time CBF condition), g_next(u) the least
// range (minus the buffered distance) over the nodes after now of the rollout {u held over
// [0, dt], the law from then on, for the horizon from t + dt}. In this
// mode the law itself is sampled at dt (held over each dt, the RK4 step `step` within), the
// target's acceleration is held up to the horizon from now and its velocity after, in both
// rollouts. Then the rollout with u = u_b (the law's input now) is the rollout of g_now
// continued by one sample: g_next(u_b) >= g_now (exactly for `brake` at rest by the horizon,
// whose terminal set is invariant), so c(u_b) >= gain' g_now >= 0 wherever g_now >= 0: there
// the backup input meets the condition. (Where g_now < 0, inside the buffer, recovery at the
// rate gain' may be out of reach: the sample is then reported unmet and the filter applies the
// candidate that comes closest. Relaxing the condition there to "no worse than the backup
// input" was tried and is worse: the unicycle's brake law at rest does not recover from a target
// that drives at it, and 8 seeds went to 0.068 m.) c is not affine in u: the row handed to the
// filter is its linearisation about an input (the clamped nominal first), by central differences
// of the composed rollout; the filter checks its answer with exact() (one more rollout),
// re-linearises about it, and where that still fails applies the point nearest it on the segment
// to fallback_input() = u_b that meets the condition (u_b itself at worst; cbf_filter.cpp).
//
// As min_range: the condition keeps d + buffer (+ k sigma of the EKF's position under output
// feedback); the reported value is the unbuffered h_b, in metres.

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/backup_set_barrier_params.hpp"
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
  BackupCondition condition = BackupCondition::continuous;
  double sample = 0.2;  // s, the zero-order hold's period (simulation.dt), for the sampled condition
};

class BackupSetBarrier final : public Barrier {
 public:
  BackupSetBarrier(const BackupSetSettings& settings, BarrierSoftness softness);
  const char* name() const override { return "backup_set"; }
  BarrierCondition condition(const BarrierContext& context) const override;
  RangeBound range_bound() const override { return RangeBound::lower; }
  double safety_distance() const override { return s_.distance; }
  double value(const BarrierContext& context) const override;
  bool linearised() const override { return s_.condition == BackupCondition::sampled; }
  ExactCheck exact(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  BarrierCondition condition_about(const BarrierContext& context, const Eigen::VectorXd& u) const override;
  Eigen::VectorXd fallback_input(const BarrierContext& context) const override;
  // The sampled condition's tolerance, m/s: exact() counts c(u) >= -kSampledTolerance as met (a
  // linearisation's solution lands on c = 0 up to its curvature); g then settles at worst
  // kSampledTolerance / gain' below its buffered bound, 1 mm at 1 /s.
  static constexpr double kSampledTolerance = 1e-3;

  // The least range (m) of the rollout from the vehicle's model state x with the target's
  // velocity v_ta and acceleration a_ta (3D, z = 0), at its nodes 0..N and (last) the tail.
  void ranges(const BackupModel& model, const Eigen::VectorXd& x, const Eigen::Vector3d& v_ta,
              const Eigen::Vector3d& a_ta, std::vector<double>& out) const;
  int nodes() const { return steps_; }

 private:
  struct Sampled;  // the sampled condition's rollouts at one feedback
  BarrierCondition sampled_condition(const BarrierContext& context, const Eigen::VectorXd* about) const;

  BackupSetSettings s_;
  int steps_;
  int hold_;  // rollout steps per sample (sampled: the law is held over each)
};

}  // namespace obs_track
