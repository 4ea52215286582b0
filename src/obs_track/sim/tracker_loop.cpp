#include "obs_track/sim/tracker_loop.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "obs_track/math/chi_square.hpp"
#include "obs_track/math/observability.hpp"
#include "obs_track/sim/fault_injection.hpp"
#include "obs_track/sim/wall_clock.hpp"

namespace obs_track {

namespace {

// Purpose tags of the random streams derived from the scenario seed: the measurements' Gaussian
// noise, the ranging link's draws (sim/range_link.hpp) and the target link's.
constexpr std::uint64_t kMeasurementNoiseStream = 1;
constexpr std::uint64_t kRangingLinkStream = 2;
constexpr std::uint64_t kTargetLinkStream = 3;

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

const TargetState kOrigin{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};

}  // namespace

TrackerLoop::TrackerLoop(const Scenario& sc, Clock::time_point run_start)
    : sc_(sc),
      run_start_(run_start),
      parts_(build_parts(sc)),
      dt_(sc.simulation.dt),
      samples_(std::lround(sc.simulation.duration / sc.simulation.dt)),
      noise_(derive_stream_seed(sc.noise.seed, kMeasurementNoiseStream)),
      link_(sc.ranging, sc.simulation.dt, derive_stream_seed(sc.noise.seed, kRangingLinkStream)),
      range_index_(parts_.vehicle->range_measurement()),
      communicated_(sc.target_link, sc.simulation.dt, derive_stream_seed(sc.noise.seed, kTargetLinkStream),
                    *parts_.target),
      x_(parts_.initial_state) {
  const Vehicle& vehicle = *parts_.vehicle;
  result_.labels = {vehicle.name(), parts_.nominal->name(), parts_.filter->name(), to_string(sc.feedback),
                    vehicle.state_names(), vehicle.input_names(), vehicle.measurement_names(),
                    parts_.estimator->state_names(), vehicle.derived_names(), parts_.filter->barrier_names(),
                    parts_.filter->safety_distance(), parts_.filter->safety_max_distance()};
  result_.labels.settle_time = sc.scores.settle_time;
  const RunLabels& labels = result_.labels;
  plant_ = vehicle.make_plant();
  integrator_ = std::make_unique<CvodeIntegrator>(with_injected_faults(*plant_, sc.fault, faulty_plant_), sc.integrator);
  // The two scores of the rows that look back over the run: the empirical Gramian's window
  // (sim/empirical_gramian.hpp) and the run's statistics. They change nothing in the run.
  const EmpiricalGramianSettings gramian_settings{sc.scores.gramian_window, sc.scores.gramian_perturbation};
  gramian_.emplace(vehicle, *parts_.target, dt_, gramian_settings);
  metrics_.emplace(labels.barrier_names, labels.safety_distance, labels.safety_max_distance, labels.settle_time);
  has_safety_ = labels.has_safety();
  if (link_.max_delay() > 0) history_ = std::make_unique<MeasurementHistory>(link_.max_delay());
  robust_.gate = sc.robust.gate_probability > 0.0 ? chi_square_quantile(sc.robust.gate_probability, 1.0) : 0.0;
  robust_.huber = sc.robust.huber_threshold;
}

void TrackerLoop::sense(long k) {
  const Vehicle& vehicle = *parts_.vehicle;
  Estimator& estimator = *parts_.estimator;
  // Sample times from the integer counter, never by accumulating dt.
  t_ = static_cast<double>(k) * dt_;
  target_ = parts_.target->at(t_);
  target_messages_ = communicated_.at(k);
  known_ = communicated_.known(t_);

  // Draw every channel's noise every sample, whatever the controller: the noise sequence is
  // then identical across the cases of a table.
  y_ = vehicle.measure(x_, target_);
  // The true state's feedback (the safety barriers' and the pursuit error's statistics only):
  // the noise-free measurement.
  y_true_ = y_;  // its storage kept from sample to sample
  true_range_ = y_[range_index_];
  for (Eigen::Index i = 0; i < y_.size(); ++i) y_[i] += parts_.noise_std[i] * noise_.next();

  truth_ = vehicle.relative(x_, target_);
  // What an estimator of the target takes as known: the tracker's own motion (relative to a
  // target at rest at the origin) and the depth difference the true range has.
  const RelativeKinematics own = vehicle.relative(x_, kOrigin);
  own_position_ = own.position;
  own_velocity_ = own.velocity;
  own_depth_ = vehicle.depth(x_);
  // The ranging link: a ping at this sample (its range may come back off a multipath), and the
  // ranges arriving now, each for the sample it was measured at.
  ping_ = link_.at(k, true_range_, y_[range_index_], arrivals_);
  MeasurementContext context{robust_, own.position, own.velocity,
                             std::sqrt(std::max(0.0, true_range_ * true_range_ - truth_.position.squaredNorm()))};
  const Clock::time_point t0 = Clock::now();
  rejected_ = 0;
  if (history_) {
    // A late range: the estimator re-runs from the sample it describes.
    context.range.fresh = false;
    history_->record(k, estimator, y_, context);
    for (const RangeArrival& a : arrivals_) history_->deliver(a.measured, range_index_, a.range);
    rejected_ = history_->update(arrivals_.empty() ? k : std::min(k, arrivals_.front().measured), k, estimator);
  } else {
    context.range.fresh = !arrivals_.empty();  // the range measured now (y's)
    estimator.update(y_, context);
    rejected_ = context.range.fresh && estimator.last_update().rejected ? 1 : 0;
  }
  result_.timings.estimation += seconds_since(t0);
}

void TrackerLoop::apply_step(long k, const MeasurementHistory::Step& step) {
  const Clock::time_point t0 = Clock::now();
  step(*parts_.estimator);
  if (history_) history_->record_step(k, step);
  result_.timings.estimation += seconds_since(t0);
}

Eigen::Vector2d TrackerLoop::navigated_position() const {
  if (sc_.unknown == EstimationUnknown::target) return own_position_;
  return known_.position + parts_.estimator->relative_position();
}

Eigen::Vector2d TrackerLoop::navigated_velocity() const {
  if (sc_.unknown == EstimationUnknown::target) return own_velocity_;
  return known_.velocity + parts_.estimator->relative_kinematics(known_).velocity;
}

void TrackerLoop::choose(long k) {
  const Vehicle& vehicle = *parts_.vehicle;
  Estimator& estimator = *parts_.estimator;
  const RunLabels& labels = result_.labels;
  LoopTimings& timing = result_.timings;
  health_.check_covariance(estimator.belief().covariance, k);

  // Under output feedback the controllers see the estimator's target: the communicated one in
  // the paper's problem, the estimate when the target is the unknown.
  if (sc_.feedback == FeedbackKind::output) estimated_target_ = estimator.controller_target(known_);
  const TargetState& seen_target = sc_.feedback == FeedbackKind::output ? estimated_target_ : target_;
  feedback_ = Feedback{t_, controller_state(sc_.feedback, vehicle, truth_.position, estimator, y_), seen_target,
                       estimator.belief().covariance, team_view_};
  box_ = vehicle.input_box(feedback_, dt_);

  Clock::time_point t0 = Clock::now();
  u_nominal_ = parts_.nominal->command(feedback_, box_);
  timing.nominal += seconds_since(t0);
  t0 = Clock::now();
  parts_.filter->filter_into(feedback_, box_, u_nominal_, filtered_);  // kept from step to step
  timing.filter += seconds_since(t0);
  health_.check_barrier(filtered_);
  if (!filtered_.u.allFinite() || !u_nominal_.allFinite()) {
    throw RunError("controller produced a non-finite input at " + describe_state(t_, x_, labels.state_names));
  }
}

bool TrackerLoop::joint_part(JointTracker& out) const {
  return parts_.filter->joint_part(feedback_, box_, u_nominal_, filtered_.u, out);
}

void TrackerLoop::record(long /*k*/) {
  const Vehicle& vehicle = *parts_.vehicle;
  Estimator& estimator = *parts_.estimator;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd& u_nominal = u_nominal_;
  SampleRecord& s = s_;
  s.t = t_;
  s.true_state = x_;
  s.derived = vehicle.derived(x_);
  s.target_position = target_.position;
  s.true_relative = truth_.position;
  s.true_range = true_range_;
  s.true_relative_velocity = truth_.velocity;
  s.estimate = estimator.belief().mean;
  s.estimated_relative = estimator.relative_position();
  s.measurement = y_;
  s.u_nominal = u_nominal;
  s.u = filtered_.u;
  s.nominal_solve = parts_.nominal->last_solve();
  const double d = determinant(truth_);
  s.barrier_true = d * d;
  s.barrier_filter = filtered_.barrier;
  s.filter_residual = filtered_.residual;
  s.filter_status = filtered_.status;
  s.filter_solve = filtered_.solve;
  s.inv_cond_true = inverse_condition(truth_);
  s.inv_cond_estimate = inverse_condition(estimator.relative_kinematics(known_));
  s.inv_cond_full = vehicle.full_observability_inverse_condition(x_, target_, filtered_.u);
  s.barriers = filtered_.barriers;
  s.ekf_pos_var_max = largest_eigenvalue_2x2(estimator.relative_position_covariance());
  s.gramian_inv_cond = gramian_->add(s);
  // The true state's feedback, one object for the run: its covariance keeps its storage.
  true_feedback_.t = t_;
  true_feedback_.state = vehicle.feedback_state(truth_.position, y_true_);
  true_feedback_.target = target_;
  true_feedback_.covariance = estimator.belief().covariance;
  true_feedback_.team = team_view_;
  s.range_fresh = !arrivals_.empty();
  s.range_rejected = rejected_;
  s.target_messages = target_messages_;
  s.ping_sent = ping_.sent;
  s.ping_lost = ping_.lost;
  s.ping_multipath = ping_.multipath;
  const UpdateReport update = estimator.last_update();
  s.nis = update.dof > 0 ? update.nis : nan;
  s.nis_dof = update.dof;
  s.nees_position = normalized_error_squared(s.estimated_relative - s.true_relative, estimator.relative_position_covariance());
  if (const std::optional<Eigen::VectorXd> e = estimator.state_error(vehicle, x_, target_)) {
    s.nees = e->dot(estimator.belief().covariance.ldlt().solve(*e));
    s.target_err = e->head(std::min<Eigen::Index>(4, e->size())).norm();  // position and velocity
  } else {
    s.nees = s.target_err = nan;
  }
  s.pursuit_err = parts_.nominal->tracking_error(true_feedback_);
  if (has_safety_) {
    s.safety_true = parts_.filter->safety_value(true_feedback_);
    s.safety_filter = parts_.filter->last_safety_value();  // the conditions filter() evaluated
  } else {
    s.safety_true = s.safety_filter = nan;
  }
  metrics_->add(s);
}

void TrackerLoop::advance(long k) {
  Estimator& estimator = *parts_.estimator;
  LoopTimings& timing = result_.timings;
  plant_->hold(filtered_.u);
  Clock::time_point t0 = Clock::now();
  const double t = static_cast<double>(k) * dt_;
  const double t_next = static_cast<double>(k + 1) * dt_;
  try {
    integrator_->advance(t, t_next, x_);
  } catch (const IntegrationError& e) {
    const Eigen::VectorXd& reached = e.state().size() == x_.size() ? e.state() : x_;
    throw RunError(std::string(e.what()) + " at " + describe_state(e.time(), reached, result_.labels.state_names));
  }
  timing.integration += seconds_since(t0);
  health_.check_rotation(plant_->rotation_drift());

  t0 = Clock::now();
  // The estimator's prediction moves with the target as known: its motion extrapolated to the
  // next sample from what has arrived by now.
  const TargetState known_next = communicated_.known(t_next);
  if (history_) history_->record_prediction(k, filtered_.u, dt_, known_, known_next);
  estimator.predict(filtered_.u, dt_, known_, known_next);
  timing.estimation += seconds_since(t0);
  health_.check_covariance(estimator.belief().covariance, k + 1);
  if (!estimator.belief().mean.allFinite()) {
    throw RunError("estimator produced a non-finite estimate at " + describe_state(t_next, x_, result_.labels.state_names));
  }
}

RunResult TrackerLoop::finish() {
  result_.integrator = integrator_->stats();
  result_.health = health_.health();
  result_.timings.total = seconds_since(run_start_) - output_seconds_;
  result_.metrics = metrics_->finish(result_.timings, result_.integrator, result_.health);
  return result_;
}

}  // namespace obs_track
