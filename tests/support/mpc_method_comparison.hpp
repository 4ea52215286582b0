#pragma once
// The observability MPC's solution methods side by side at the same states: the feedback of
// every sample of a recorded closed-loop run is rebuilt as the loop built it
// (sim/closed_loop.cpp), and two fresh controllers, one per method, are handed the same sequence
// of feedbacks and boxes, each warm-starting from its own previous plan as in a run. At each
// sample the cost each reached (of the plan it returned, the same function for both) is kept.

#include <cmath>
#include <memory>
#include <vector>

#include "obs_track/vehicles/unicycle/unicycle_part.hpp"
#include "obs_track/vehicles/glider/glider_observability_mpc.hpp"
#include "obs_track/vehicles/unicycle/unicycle_observability_mpc.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/glider/glider_part.hpp"

namespace obs_track::test {

struct MethodStep {
  double reference = 0.0;  // the cost reached by method reference
  double candidate = 0.0;  // the cost reached by the method compared
  int reference_evaluations = 0, candidate_evaluations = 0;
  bool reproduces_run = false;  // the reference's input equals the run's nominal input bit for bit
};

// No worse: the candidate's cost at most the reference's plus 1e-12 (absolute, m^2 s: the
// cost's round-off near the target, where it is ~1e-8) plus 1e-9 of its magnitude.
inline bool no_worse(const MethodStep& s) {
  return s.candidate <= s.reference + 1e-12 + 1e-9 * std::abs(s.reference);
}

// The feedback each sample of `run` gave its controller, and the box.
struct RecordedSample {
  Feedback feedback;
  InputBox box;
  Eigen::VectorXd u_nominal;
};

inline std::vector<RecordedSample> recorded_samples(const Scenario& sc, const RunRecord& run) {
  const LoopParts parts = build_parts(sc);
  std::vector<RecordedSample> out;
  for (const SampleRecord& s : run.samples) {
    const Eigen::Vector2d position = sc.feedback == FeedbackKind::output ? s.estimated_relative : s.true_relative;
    RecordedSample r;
    r.feedback = Feedback{s.t, parts.vehicle->feedback_state(position, s.measurement), parts.target->at(s.t), {}};
    r.box = parts.vehicle->input_box(r.feedback, sc.simulation.dt);
    r.u_nominal = s.u_nominal;
    out.push_back(std::move(r));
  }
  return out;
}

// The scenario's controller with another method.
inline ObservabilityMpcParams with_method(ObservabilityMpcParams p, ObservabilityMpcMethod m) {
  p.method = m;
  return p;
}

inline std::vector<MethodStep> compare_unicycle(const Scenario& sc, const std::vector<RecordedSample>& samples,
                                                const ObservabilityMpcParams& candidate) {
  const double dt = sc.simulation.dt;
  UnicycleObservabilityMpc ref(with_method(sc.nominals.of<ObservabilityMpcParams>(), ObservabilityMpcMethod::reference), spec_of<UnicyclePart>(sc).vehicle, dt);
  UnicycleObservabilityMpc cand(candidate, spec_of<UnicyclePart>(sc).vehicle, dt);
  std::vector<MethodStep> steps;
  for (const RecordedSample& r : samples) {
    MethodStep s;
    const Eigen::VectorXd u = ref.command(r.feedback, r.box);
    cand.command(r.feedback, r.box);
    s.reproduces_run = u.size() == r.u_nominal.size() && u == r.u_nominal;
    s.reference = observability_mpc_cost(ref.params(), r.feedback, dt, ref.plan(), nullptr);
    s.candidate = observability_mpc_cost(ref.params(), r.feedback, dt, cand.plan(), nullptr);
    s.reference_evaluations = ref.last_solve().evaluations;
    s.candidate_evaluations = cand.last_solve().evaluations;
    steps.push_back(s);
  }
  return steps;
}

inline std::vector<MethodStep> compare_glider(const Scenario& sc, const std::vector<RecordedSample>& samples,
                                              const ObservabilityMpcParams& candidate) {
  const double dt = sc.simulation.dt;
  const GliderSpec& g = spec_of<GliderPart>(sc);
  const double depth0 = g.initial.depth;
  GliderObservabilityMpc ref(g.vehicle, g.backstepping, with_method(sc.nominals.of<ObservabilityMpcParams>(), ObservabilityMpcMethod::reference),
                             dt, depth0);
  GliderObservabilityMpc cand(g.vehicle, g.backstepping, candidate, dt, depth0);
  const ObservabilityMpcParams& p = sc.nominals.of<ObservabilityMpcParams>();
  std::vector<MethodStep> steps;
  for (const RecordedSample& r : samples) {
    MethodStep s;
    const Eigen::VectorXd u = ref.command(r.feedback, r.box);
    cand.command(r.feedback, r.box);
    s.reproduces_run = u.size() == r.u_nominal.size() && u == r.u_nominal;
    s.reference = glider_observability_mpc_cost(g.vehicle, p, r.feedback, dt, ref.held_m0(), ref.held_rp1(), ref.plan(), nullptr);
    s.candidate = glider_observability_mpc_cost(g.vehicle, p, r.feedback, dt, cand.held_m0(), cand.held_rp1(), cand.plan(), nullptr);
    s.reference_evaluations = ref.last_solve().evaluations;
    s.candidate_evaluations = cand.last_solve().evaluations;
    steps.push_back(s);
  }
  return steps;
}

}  // namespace obs_track::test
