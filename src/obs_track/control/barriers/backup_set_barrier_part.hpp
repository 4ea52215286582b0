#pragma once
// The backup-set safety barrier as a registered part (barrier_registry.hpp): its parameters,
// keys and builder (backup_set_barrier.cpp). It needs the vehicle's backup model.

#include <array>
#include <cmath>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/control/barriers/backup_set_barrier_params.hpp"
#include "obs_track/vehicles/backup_law.hpp"

namespace obs_track {

struct BackupSetBarrierPart {
  using Params = BackupSetBarrierParams;
  static constexpr const char* description =
      "safety kept by a backup controller: h_b = least range of a rollout of the vehicle's backup law "
      "(and of its straight-line tail beyond the horizon) - distance >= 0; first order: h_b' + gain h_b >= 0, "
      "h_b' by central differences of rollouts";
  static constexpr RangeBound range_bound = RangeBound::lower;
  static constexpr VehicleCapability needs = VehicleCapability::backup_model;

  // Its rollouts' cost per sample, in plain samples (scenario/run_work.hpp): horizon / step RK4
  // steps, 5.1 us a step per sample measured on the glider's continuous condition (central
  // differences of rollouts over its inputs: the costliest; the AUV's sampled condition took
  // 2.0 us), over a 25 us plain sample. All of it counts: no other barrier rolls out.
  static constexpr double kRolloutStepWork = 0.2;
  static double work_per_sample(const Params& p) { return std::ceil(p.horizon / p.step) * kRolloutStepWork; }

  template <class Keys>
  static void declare(Keys& k, Params& p, const BarrierKeyOptions&) {
    declare_safety_distance(k, p);
    k.real("gain", p.gain, barrier_bounds::kRate, "1/s", "class-K gain of the first-order condition h_b' + gain h_b >= 0");
    k.real("horizon", p.horizon, KeyRange::positive.at_most(600.0, "s: ten minutes of rollout per sample"), "s",
           "length of the backup rollout; at least the vehicle's time to come to rest under the law");
    k.real("step", p.step, KeyRange::positive.at_most(10.0, "s: far beyond any vehicle's time scale"), "s",
           "RK4 step of the rollout, the backup law held over each; at most horizon, "
           "horizon / step at most 10000");
    k.choice("law", p.law, kBackupLaws,
             "the backup law: brake (shed the speed at the deceleration limit and stay at rest; the glider: "
             "buoyancy and moving mass reversed against its vertical motion) or turn_away (brake and turn "
             "away from the target at the turn limit, the AUV's heave away from the target's depth; the "
             "glider: buoyancy away from the target's depth, tail at its limit turning away) or match (take up the "
             "target's velocity, relative rest; the glider: buoyancy away from its depth, tail turning onto "
             "its course)");
    k.choice("condition", p.condition, kBackupConditions,
             "how the condition sees the input: continuous (h_b' + gain h_b >= 0, the rollout's "
             "sensitivity to u at this instant) or sampled (the input held for one sample, "
             "simulation.dt, then the backup law: h_b after the hold >= (1 - gain dt) h_b now, "
             "linearised by differences of that rollout, the chosen input checked by one more rollout "
             "and replaced by the backup law's own input where it fails)");
    declare_softness(k, p);
  }
  static std::unique_ptr<Barrier> build(const Params& p, const BarrierBuildContext& context);
};

}  // namespace obs_track
