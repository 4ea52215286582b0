#include "obs_track/sim/closed_loop.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "obs_track/math/chi_square.hpp"
#include "obs_track/math/gaussian.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/sim/communicated_target.hpp"
#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/sim/empirical_gramian.hpp"
#include "obs_track/sim/fault_injection.hpp"
#include "obs_track/sim/measurement_history.hpp"
#include "obs_track/sim/range_link.hpp"
#include "obs_track/sim/run_health.hpp"

namespace obs_track {

namespace {

// Purpose tags of the random streams derived from the scenario seed: the measurements' Gaussian
// noise, the ranging link's draws (sim/range_link.hpp) and the target link's (tag 3).
constexpr std::uint64_t kMeasurementNoiseStream = 1;
constexpr std::uint64_t kRangingLinkStream = 2;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string describe_state(double t, const Eigen::VectorXd& x, const std::vector<std::string>& names) {
  std::ostringstream os;
  os.precision(10);
  os << "t = " << t << " s, state";
  for (Eigen::Index i = 0; i < x.size(); ++i) os << ' ' << names[static_cast<std::size_t>(i)] << '=' << x[i];
  return os.str();
}

double inverse_condition(const RelativeKinematics& k) {
  return inverse_condition_number_2x2(k.position.x(), k.position.y(), k.velocity.x(), k.velocity.y());
}

// e^T P^-1 e for the 2 x 2 position block (NaN where P is singular).
double normalized_error_squared(const Eigen::Vector2d& e, const Eigen::Matrix2d& P) {
  const double det = P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0);
  if (!(det > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return (P(1, 1) * e.x() * e.x() - (P(0, 1) + P(1, 0)) * e.x() * e.y() + P(0, 0) * e.y() * e.y()) / det;
}

double determinant(const RelativeKinematics& k) {
  return k.position.x() * k.velocity.y() - k.position.y() * k.velocity.x();
}

// The controllers' state: under state feedback the true relative position and the measured rest
// (the vehicle's layout); under output feedback the estimator's (Estimator::controller_state).
Eigen::VectorXd controller_state(FeedbackKind kind, const Vehicle& vehicle, const Eigen::Vector2d& truth,
                                 const Estimator& estimator, const Eigen::VectorXd& y) {
  switch (kind) {
    case FeedbackKind::state: return vehicle.feedback_state(truth, y);
    case FeedbackKind::output: return estimator.controller_state(vehicle, y);
  }
  throw std::logic_error("controller_state: unknown feedback kind");
}

}  // namespace

RunResult run_closed_loop(const Scenario& sc, SampleSink& sink) {
  const Clock::time_point run_start = Clock::now();
  LoopParts parts = build_parts(sc);
  const Vehicle& vehicle = *parts.vehicle;
  const double dt = sc.simulation.dt;
  const long samples = std::lround(sc.simulation.duration / dt);

  RunResult result;
  result.labels = {vehicle.name(), parts.nominal->name(), parts.filter->name(), to_string(sc.feedback),
                   vehicle.state_names(), vehicle.input_names(), vehicle.measurement_names(),
                   parts.estimator->state_names(), vehicle.derived_names(), parts.filter->barrier_names(),
                   parts.filter->safety_distance(), parts.filter->safety_max_distance()};
  result.labels.settle_time = sc.scores.settle_time;
  const RunLabels& labels = result.labels;
  // The sink's own time (formatting and writing the timeseries) is output, not the run's cost.
  double output_seconds = 0.0;
  Clock::time_point t0 = Clock::now();
  sink.begin(labels);
  output_seconds += seconds_since(t0);

  std::unique_ptr<Plant> plant = vehicle.make_plant();
  std::unique_ptr<OdeSystem> faulty_plant;
  CvodeIntegrator integrator(with_injected_faults(*plant, sc.fault, faulty_plant), sc.integrator);
  HealthMonitor health;
  GaussianStream noise(derive_stream_seed(sc.noise.seed, kMeasurementNoiseStream));
  Estimator& estimator = *parts.estimator;
  LoopTimings& timing = result.timings;
  // The two scores of the rows that look back over the run: the empirical Gramian's window
  // (sim/empirical_gramian.hpp) and the run's statistics. They change nothing in the run.
  const EmpiricalGramianSettings gramian_settings{sc.scores.gramian_window, sc.scores.gramian_perturbation};
  EmpiricalGramianWindow gramian(vehicle, *parts.target, dt, gramian_settings);
  MetricsAccumulator metrics(labels.barrier_names, labels.safety_distance, labels.safety_max_distance,
                             labels.settle_time);
  const bool has_safety = labels.has_safety();
  // One row object for the whole run: its vectors keep their storage from sample to sample.
  SampleRecord s;
  FilterResult filtered;  // filled by the filter at every sample, its storage reused

  RangeLink link(sc.ranging, dt, derive_stream_seed(sc.noise.seed, kRangingLinkStream));
  std::vector<RangeArrival> arrivals;
  const Eigen::Index range_index = vehicle.range_measurement();
  // The history to re-process late ranges, only when one can be late.
  std::unique_ptr<MeasurementHistory> history =
      link.max_delay() > 0 ? std::make_unique<MeasurementHistory>(link.max_delay()) : nullptr;
  // The target as the tracker knows it (the paper's problem: communicated over target_link).
  constexpr std::uint64_t kTargetLinkStream = 3;
  CommunicatedTarget communicated(sc.target_link, dt, derive_stream_seed(sc.noise.seed, kTargetLinkStream), *parts.target);
  RangeUpdate robust;
  robust.gate = sc.robust.gate_probability > 0.0 ? chi_square_quantile(sc.robust.gate_probability, 1.0) : 0.0;
  robust.huber = sc.robust.huber_threshold;
  const TargetState kOrigin{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  TargetState estimated_target;  // the controllers' target under output feedback, its storage kept
  const double nan = std::numeric_limits<double>::quiet_NaN();

  Eigen::VectorXd y_true;  // the noise-free measurement of each sample
  Feedback true_feedback;   // the controllers' view of the true state at each sample

  Eigen::VectorXd x = parts.initial_state;
  for (long k = 0; k <= samples; ++k) {
    // Sample times from the integer counter, never by accumulating dt.
    const double t = static_cast<double>(k) * dt;
    const TargetState target = parts.target->at(t);
    const int target_messages = communicated.at(k);
    const TargetState known = communicated.known(t);

    // Draw every channel's noise every sample, whatever the controller: the noise sequence is
    // then identical across the cases of a table.
    Eigen::VectorXd y = vehicle.measure(x, target);
    // The true state's feedback (the safety barriers' and the pursuit error's statistics only):
    // the noise-free measurement.
    y_true = y;  // its storage kept from sample to sample
    const double true_range = y[vehicle.range_measurement()];
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += parts.noise_std[i] * noise.next();

    const RelativeKinematics truth = vehicle.relative(x, target);
    // What an estimator of the target takes as known: the tracker's own motion (relative to a
    // target at rest at the origin) and the depth difference the true range has.
    const RelativeKinematics own = vehicle.relative(x, kOrigin);
    // The ranging link: a ping at this sample (its range may come back off a multipath), and the
    // ranges arriving now, each for the sample it was measured at.
    const PingEvent ping = link.at(k, true_range, y[range_index], arrivals);
    MeasurementContext context{robust, own.position, own.velocity,
                               std::sqrt(std::max(0.0, true_range * true_range - truth.position.squaredNorm()))};
    t0 = Clock::now();
    int rejected = 0;
    if (history) {
      // A late range: the estimator re-runs from the sample it describes.
      context.range.fresh = false;
      history->record(k, estimator, y, context);
      for (const RangeArrival& a : arrivals) history->deliver(a.measured, range_index, a.range);
      rejected = history->update(arrivals.empty() ? k : std::min(k, arrivals.front().measured), k, estimator);
    } else {
      context.range.fresh = !arrivals.empty();  // the range measured now (y's)
      estimator.update(y, context);
      rejected = context.range.fresh && estimator.last_update().rejected ? 1 : 0;
    }
    timing.estimation += seconds_since(t0);
    health.check_covariance(estimator.belief().covariance, k);

    // Under output feedback the controllers see the estimator's target: the communicated one in
    // the paper's problem, the estimate when the target is the unknown.
    if (sc.feedback == FeedbackKind::output) estimated_target = estimator.controller_target(known);
    const TargetState& seen_target = sc.feedback == FeedbackKind::output ? estimated_target : target;
    const Feedback feedback{t, controller_state(sc.feedback, vehicle, truth.position, estimator, y), seen_target,
                            estimator.belief().covariance};
    const InputBox box = vehicle.input_box(feedback, dt);

    t0 = Clock::now();
    const Eigen::VectorXd u_nominal = parts.nominal->command(feedback, box);
    timing.nominal += seconds_since(t0);
    t0 = Clock::now();
    parts.filter->filter_into(feedback, box, u_nominal, filtered);  // kept from step to step
    timing.filter += seconds_since(t0);
    health.check_barrier(filtered);
    if (!filtered.u.allFinite() || !u_nominal.allFinite()) {
      throw RunError("controller produced a non-finite input at " + describe_state(t, x, labels.state_names));
    }

    s.t = t;
    s.true_state = x;
    s.derived = vehicle.derived(x);
    s.target_position = target.position;
    s.true_relative = truth.position;
    s.true_range = true_range;
    s.true_relative_velocity = truth.velocity;
    s.estimate = estimator.belief().mean;
    s.estimated_relative = estimator.relative_position();
    s.measurement = y;
    s.u_nominal = u_nominal;
    s.u = filtered.u;
    s.nominal_solve = parts.nominal->last_solve();
    const double d = determinant(truth);
    s.barrier_true = d * d;
    s.barrier_filter = filtered.barrier;
    s.filter_residual = filtered.residual;
    s.filter_status = filtered.status;
    s.filter_solve = filtered.solve;
    s.inv_cond_true = inverse_condition(truth);
    s.inv_cond_estimate = inverse_condition(estimator.relative_kinematics(known));
    s.inv_cond_full = vehicle.full_observability_inverse_condition(x, target, filtered.u);
    s.barriers = filtered.barriers;
    s.ekf_pos_var_max = largest_eigenvalue_2x2(estimator.relative_position_covariance());
    s.gramian_inv_cond = gramian.add(s);
    // The true state's feedback, one object for the run: its covariance keeps its storage.
    true_feedback.t = t;
    true_feedback.state = vehicle.feedback_state(truth.position, y_true);
    true_feedback.target = target;
    true_feedback.covariance = estimator.belief().covariance;
    s.range_fresh = !arrivals.empty();
    s.range_rejected = rejected;
    s.target_messages = target_messages;
    s.ping_sent = ping.sent;
    s.ping_lost = ping.lost;
    s.ping_multipath = ping.multipath;
    const UpdateReport update = estimator.last_update();
    s.nis = update.dof > 0 ? update.nis : nan;
    s.nis_dof = update.dof;
    s.nees_position = normalized_error_squared(s.estimated_relative - s.true_relative, estimator.relative_position_covariance());
    if (const std::optional<Eigen::VectorXd> e = estimator.state_error(vehicle, x, target)) {
      s.nees = e->dot(estimator.belief().covariance.ldlt().solve(*e));
      s.target_err = e->head(std::min<Eigen::Index>(4, e->size())).norm();  // position and velocity
    } else {
      s.nees = s.target_err = nan;
    }
    s.pursuit_err = parts.nominal->tracking_error(true_feedback);
    if (has_safety) {
      s.safety_true = parts.filter->safety_value(true_feedback);
      s.safety_filter = parts.filter->last_safety_value();  // the conditions filter() evaluated
    } else {
      s.safety_true = s.safety_filter = std::numeric_limits<double>::quiet_NaN();
    }
    metrics.add(s);
    t0 = Clock::now();
    sink.add(s);
    output_seconds += seconds_since(t0);

    if (k == samples) break;

    plant->hold(filtered.u);
    t0 = Clock::now();
    const double t_next = static_cast<double>(k + 1) * dt;
    try {
      integrator.advance(t, t_next, x);
    } catch (const IntegrationError& e) {
      const Eigen::VectorXd& reached = e.state().size() == x.size() ? e.state() : x;
      throw RunError(std::string(e.what()) + " at " + describe_state(e.time(), reached, labels.state_names));
    }
    timing.integration += seconds_since(t0);
    health.check_rotation(plant->rotation_drift());

    t0 = Clock::now();
    // The estimator's prediction moves with the target as known: its motion extrapolated to the
    // next sample from what has arrived by now.
    const TargetState known_next = communicated.known(t_next);
    if (history) history->record_prediction(k, filtered.u, dt, known, known_next);
    estimator.predict(filtered.u, dt, known, known_next);
    timing.estimation += seconds_since(t0);
    health.check_covariance(estimator.belief().covariance, k + 1);
    if (!estimator.belief().mean.allFinite()) {
      throw RunError("estimator produced a non-finite estimate at " + describe_state(t_next, x, labels.state_names));
    }
  }
  result.integrator = integrator.stats();
  result.health = health.health();
  timing.total = seconds_since(run_start) - output_seconds;
  result.metrics = metrics.finish(timing, result.integrator, result.health);
  return result;
}

RunRecord run_closed_loop(const Scenario& sc) {
  CollectingSink sink;
  sink.samples.reserve(static_cast<std::size_t>(std::lround(sc.simulation.duration / sc.simulation.dt) + 1));
  RunResult result = run_closed_loop(sc, sink);
  RunRecord record;
  record.labels = std::move(result.labels);
  record.samples = std::move(sink.samples);
  record.timings = result.timings;
  record.integrator = result.integrator;
  record.health = result.health;
  return record;
}

}  // namespace obs_track
