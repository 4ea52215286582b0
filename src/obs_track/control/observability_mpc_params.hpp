#pragma once
// The observability-optimising MPC the paper compares against (Eq. 23; docs/model/controllers.md,
// "Observability MPC"), its parameters and keys (controller.observability_mpc), declared once:
// minimise sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j) over N held inputs, by NLopt
// SLSQP warm-started from the shifted previous solution. The unicycle optimises both inputs
// with its exact step; the glider optimises its tail angle over the model integrated by RK4
// (vehicles/glider/glider_observability_mpc.hpp says why and how), so only the glider has
// `prediction_step`. The horizon and evaluations are work limits (scenario_limits.hpp).

#include <array>
#include <climits>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// The observability metric O of paper Eq. 23, evaluated on O_p of the predicted state.
enum class ObservabilityMetric {
  barrier,            // O = -B = -det(O_p)^2: the paper's choice for Table III
  inverse_condition,  // O = -sigma_min / sigma_max of O_p (the other metric of the paper's [18])
};
inline constexpr std::array kObservabilityMetrics{ObservabilityMetric::barrier, ObservabilityMetric::inverse_condition};
const char* to_string(ObservabilityMetric);

// How the horizon problem is solved. fast reaches the reference's cost or a lower one at every
// one of the 7,506 samples per vehicle of seeds 1-3, a 10-evaluation probe from the mirrored
// warm start guarding the unicycle against the other of a near-mirror pair of minima. The
// problem is not convex, so this is measured, not proven: 1 unicycle sample of 12,510 of seeds
// 4-8 ends higher. It is the default since 2026-12-17, through the re-baselining script with
// every statistical guard held (docs/results/observability-mpc.md).
enum class ObservabilityMpcMethod {
  reference,  // SLSQP on the raw cost (Table III's results until 2026-12-17)
  fast,       // unicycle: SLSQP on the cost divided by its magnitude at the warm start (fewer evaluations), then
              // a short probe from the mirrored warm start, continued if close, the lower end point kept;
              // glider: forward instead of central differences (one tail re-simulation per input, not two)
};
inline constexpr std::array kObservabilityMpcMethods{ObservabilityMpcMethod::reference, ObservabilityMpcMethod::fast};
const char* to_string(ObservabilityMpcMethod);

struct ObservabilityMpcParams {
  int horizon = 5;             // N steps of dt
  double beta = 0.3;           // weight of the tracking term, in [0, 1]
  ObservabilityMetric metric = ObservabilityMetric::barrier;
  int max_evaluations = 200;   // SLSQP objective evaluations per sample, at most (NLopt maxeval)
  double tolerance = 1e-8;     // relative tolerance on the decision variables
  double prediction_step = 0.05;  // glider only: RK4 step of the horizon's prediction, s
  ObservabilityMpcMethod method = ObservabilityMpcMethod::fast;
};

// `integrated_prediction`: the vehicle predicts the horizon by integrating its model (the
// glider), which the prediction step sets.
template <class Keys>
void declare_keys(Keys& keys, ObservabilityMpcParams& p, bool integrated_prediction) {
  keys.integer("horizon", p.horizon, 1, INT_MAX, "steps", "N, steps of simulation.dt in the horizon (5 steps = 1 s)");
  keys.real("beta", p.beta, KeyRange::unit_interval, "-",
            "weight of the tracking term; 1 - beta weighs the observability term");
  keys.choice("metric", p.metric, kObservabilityMetrics,
              "O: barrier (O = -B, B = det(O_p)^2 as for the CBF, the paper's) or inverse_condition "
              "(O = -sigma_min/sigma_max of O_p)");
  keys.integer("max_evaluations", p.max_evaluations, 1, INT_MAX, "-", "most SLSQP evaluations per sample");
  keys.real("tolerance", p.tolerance,
            KeyRange::between(1e-15, 1.0,
                              "relative: below double precision SLSQP cannot meet it and runs to max_evaluations; "
                              "1 is the whole input"),
            "-", "SLSQP's relative tolerance on the inputs, which ends the search");
  keys.choice("method", p.method, kObservabilityMpcMethods,
              "how the horizon problem is solved: fast (the default since 2026-12-17: the unicycle's cost divided by "
              "its magnitude at the warm start, then a short probe from the mirrored warm start, the lower end kept; "
              "the glider's gradient by forward differences; a cost no higher than reference's on nearly every "
              "sample, in less time) or reference (SLSQP on the raw cost, Table III's results before that date)");
  if (integrated_prediction) {
    keys.real("prediction_step", p.prediction_step,
              KeyRange::positive.at_most(100.0, "s: the step used is at most simulation.dt"), "s",
              "longest RK4 step of the model over the horizon: dt / ceil(dt / prediction_step) is used");
  }
}

}  // namespace obs_track
