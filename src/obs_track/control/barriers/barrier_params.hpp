#pragma once
// The barriers of the CBF filter (filter.barriers, control/barriers/), their parameters and
// keys, declared once. Each can be switched on alone or beside the others; the filter enforces
// all that are enabled in one QP. A soft barrier's condition gets a slack s >= 0 at cost
// penalty s^2 beside ||u - u_nom||^2. That at least one is enabled under filter.type cbf is a
// check after reading.

#include <array>

#include "obs_track/control/cbf_solver_params.hpp"
#include "obs_track/scenario/key_range.hpp"
#include "obs_track/vehicles/backup_model.hpp"

namespace obs_track {

// How the glider's det_op barrier sees the tail (glider only). The paper's Eq. 22 derivative
// takes the relative acceleration from the body acceleration v', where the tail enters only
// through its instantaneous side force (and drag). The tail steers mainly through the steady
// turn it sets up (psi' ~ G V_h delta, the steady spirals of the model), which v' at the current sample does not
// contain; turn_rate models the glider's horizontal acceleration as that steady turn instead.
enum class DetOpInput {
  acceleration,  // the paper's: D' from v'(u) of the model at the current state (exact, relative degree 1)
  turn_rate,     // D' from a_h = V_h (G V_h delta) n, the steady turn at the commanded tail angle
};
inline constexpr std::array kDetOpInputs{DetOpInput::acceleration, DetOpInput::turn_rate};
const char* to_string(DetOpInput);

// How the backup_set barrier's condition sees the input (control/barriers/backup_set_barrier.hpp).
enum class BackupCondition {
  continuous,  // h_b' + gain h_b >= 0, h_b' the rollout's first-order sensitivity to u at this instant
  sampled,     // h_b after holding u for one sample (the ZOH period) >= (1 - gain dt) h_b now, checked by rollout
};
inline constexpr std::array kBackupConditions{BackupCondition::continuous, BackupCondition::sampled};
const char* to_string(BackupCondition);

struct DetOpBarrierParams {        // the paper's B = det(O_p)^2 (Eq. 16), h = B - margin
  bool enabled = true;
  double margin = 0.0;             // B_min >= 0, (m^2/s)^2
  bool soft = false;
  double penalty = 1e4;
  DetOpInput input = DetOpInput::acceleration;  // glider only
};
struct InverseConditionBarrierParams {  // h = sigma_min / sigma_max of O_p - threshold
  bool enabled = false;
  double threshold = 0.1;          // in [0, 1)
  bool soft = false;
  double penalty = 1e4;
};
struct CovarianceBarrierParams {   // h = trace_max - trace(P_pos), exponential CBF
  bool enabled = false;
  double trace_max = 0.02;         // m^2
  double rate = 0.5;               // lambda, 1/s: double pole of the exponential CBF
  bool soft = false;
  double penalty = 1e4;
};
struct MinRangeBarrierParams {     // h = ||p_r||^2 - distance^2, exponential CBF
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double rate = 1.0;               // lambda, 1/s
  bool soft = false;
  double penalty = 1e4;
};
// Issue 17: h = range - distance - v_c^2 / (2 a_b), first order, a_b the vehicle's braking
// deceleration (control/barriers/stopping_distance_barrier.hpp).
struct StoppingDistanceBarrierParams {
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double gain = 1.0;               // k_h, 1/s: h' + k_h h >= 0
  double braking_scale = 1.0;      // the fraction of the vehicle's braking deceleration budgeted, (0, 1]
  double speed_margin = 0.05;      // v_m, m/s: the closing speed budgeted is v_c + v_m
  bool soft = false;
  double penalty = 1e4;
};
// Issue 17: h_b = least range of a rollout of the vehicle's backup law minus distance, first
// order (control/barriers/backup_set_barrier.hpp).
struct BackupSetBarrierParams {
  bool enabled = false;
  double distance = 0.3;           // m
  double buffer = 0.03;            // m, added to distance in the condition (sampled-data margin)
  double estimate_sigmas = 0.0;    // k: the buffer grows by k sqrt(lambda_max(P_pos)) of the EKF
  double gain = 1.0;               // 1/s: h_b' + gain h_b >= 0
  double horizon = 4.0;            // s, the rollout's length
  double step = 0.1;               // s, the rollout's RK4 step
  BackupLaw law = BackupLaw::brake;
  BackupCondition condition = BackupCondition::continuous;
  bool soft = false;
  double penalty = 1e4;
};
struct BarrierParams {
  DetOpBarrierParams det_op;
  InverseConditionBarrierParams inverse_condition;
  CovarianceBarrierParams covariance;
  MinRangeBarrierParams min_range;
  StoppingDistanceBarrierParams stopping_distance;
  BackupSetBarrierParams backup_set;
};

namespace barrier_bounds {
// A pole of 1e3/s is a time constant of 1 ms, 200 times shorter than the sample period: the
// sampled condition cannot follow it.
inline constexpr KeyRange kRate = KeyRange::positive.at_most(1e3, "1/s: a time constant far below the sample period");
inline constexpr KeyRange kDistance = KeyRange::positive.at_most(1e4, "m: ten kilometres, beyond any run's distances");
}  // namespace barrier_bounds

template <class Keys, class Params>
void declare_softness(Keys& keys, Params& p) {
  keys.boolean("soft", p.soft, "true: a slack with the penalty below; false: a hard constraint");
  keys.real("penalty", p.penalty, KeyRange::positive, "-", "weight of the slack squared");
}

// The keys every safety barrier on a least distance shares (min_range, stopping_distance,
// backup_set): on or off, the distance, the sampled-data buffer and the estimate's sigmas.
template <class Keys, class Params>
void declare_safety_distance(Keys& keys, Params& p) {
  using namespace barrier_bounds;
  keys.boolean("enabled", p.enabled, "enforce this barrier");
  keys.real("distance", p.distance, kDistance, "m", "least distance to the target on the filter's position");
  keys.real("buffer", p.buffer, KeyRange::non_negative.at_most(1e4, "m: as the distance"), "m",
            "added to distance in the condition only: the sampled-data margin");
  keys.real("estimate_sigmas", p.estimate_sigmas,
            KeyRange::non_negative.at_most(100.0, "standard deviations: 100 sigma excludes everything"), "-",
            "k: the buffer grows by k EKF position standard deviations, k sqrt(lambda_max(P_pos))");
}

// `det_op_input`: the vehicle's det_op barrier can see its input in two ways (the glider).
template <class Keys>
void declare_keys(Keys& keys, BarrierParams& b, bool det_op_input) {
  using namespace barrier_bounds;
  keys.section("det_op", "the paper's h = B - margin, B = det(O_p)^2 (Eq. 16), first order: dh/dt + gamma h >= 0",
               [&](auto& k) {
                 k.boolean("enabled", b.det_op.enabled, "enforce this barrier");
                 k.real("margin", b.det_op.margin, KeyRange::non_negative, "(m^2/s)^2",
                        "B_min: 0 is the paper's barrier; > 0 excludes a band around D = 0");
                 declare_softness(k, b.det_op);
                 if (det_op_input) {
                   k.choice("input", b.det_op.input, kDetOpInputs,
                            "how D' sees the tail: acceleration (the paper's, from the model's body acceleration at "
                            "this sample: the tail's instantaneous side force) or turn_rate (the horizontal "
                            "acceleration as the steady turn V_h (G V_h delta), G = controller.backstepping.turn_gain)");
                 }
               });
  keys.section("inverse_condition",
               "h = sigma_min/sigma_max of O_p - threshold (paper Sec. IV-E), first order with gamma", [&](auto& k) {
                 k.boolean("enabled", b.inverse_condition.enabled, "enforce this barrier");
                 k.real("threshold", b.inverse_condition.threshold,
                        KeyRange::unit_interval.below(1.0, "sigma_min / sigma_max is at most 1"), "-",
                        "lowest inverse condition number kept");
                 declare_softness(k, b.inverse_condition);
               });
  keys.section("covariance",
               "h = trace_max - trace(P_pos) of the EKF, exponential CBF on the continuous Riccati equation",
               [&](auto& k) {
                 k.boolean("enabled", b.covariance.enabled, "enforce this barrier");
                 k.real("trace_max", b.covariance.trace_max, KeyRange::positive.at_most(1e8, "m^2: a std of 10 km"),
                        "m^2", "bound on trace of the EKF's position covariance");
                 k.real("rate", b.covariance.rate, kRate, "1/s", "repeated pole of the exponential CBF");
                 declare_softness(k, b.covariance);
               });
  keys.section("min_range", "safety: h = range^2 - distance^2 >= 0, exponential CBF (relative degree 2)", [&](auto& k) {
    declare_safety_distance(k, b.min_range);
    k.real("rate", b.min_range.rate, kRate, "1/s", "double pole of the exponential CBF");
    declare_softness(k, b.min_range);
  });
  keys.section("stopping_distance",
               "safety that sees the braking limit: h = range - distance - max(0, v_c)^2 / (2 a_b) >= 0, v_c the "
               "closing speed, a_b the vehicle's braking deceleration; first order: h' + gain h >= 0",
               [&](auto& k) {
                 auto& p = b.stopping_distance;
                 declare_safety_distance(k, p);
                 k.real("gain", p.gain, kRate, "1/s", "class-K gain of the first-order condition h' + gain h >= 0");
                 // Floor (issue 13, class 3): at 1e-200 the stopping term v_c^2 / (2 a_b) swamped the range
                 // by 1e198 and the condition lost it, a run closing to 3 cm of a 0.3 m distance with
                 // exit 0; at 5e-324 it overflowed (exit 3). Down to 1e-12 the runs are unchanged.
                 k.real("braking_scale", p.braking_scale,
                        KeyRange::between(1e-6, 1.0, "a millionth of the vehicle's limit, below which v_c^2 / (2 a_b) "
                                                     "swamps the range; at most the vehicle's own limit"),
                        "-",
                        "fraction of the vehicle's braking deceleration a_b the stopping distance budgets; below 1 "
                        "leaves the rest for the line of sight turning and the target's own motion");
                 k.real("speed_margin", p.speed_margin, KeyRange::non_negative.at_most(100.0, "m/s: beyond any vehicle's speed"),
                        "m/s", "v_m: the stopping distance is that of the closing speed v_c + v_m, so that the input "
                        "reaches h also at v_c = 0 (and down to -v_m) and the set can be re-entered; costs v_m^2 / (2 a_b) of range");
                 declare_softness(k, p);
               });
  keys.section("backup_set",
               "safety kept by a backup controller: h_b = least range of a rollout of the vehicle's backup law "
               "(and of its straight-line tail beyond the horizon) - distance >= 0; first order: h_b' + gain h_b >= 0, "
               "h_b' by central differences of rollouts",
               [&](auto& k) {
                 auto& p = b.backup_set;
                 declare_safety_distance(k, p);
                 k.real("gain", p.gain, kRate, "1/s", "class-K gain of the first-order condition h_b' + gain h_b >= 0");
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
               });
}

struct CbfParams {
  double gamma = 0.1;  // linear class-K gain alpha(B) = gamma B, 1/s (glider default 0.5)
  BarrierParams barriers;  // det_op alone by default: the paper's filter
  CbfSolverParams solver;
};

}  // namespace obs_track
