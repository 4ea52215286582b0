#pragma once
// One tracker's closed loop, sample by sample, in the phases a team needs to reach between
// (docs/model/estimation.md, "Order of a sample"):
//   sense(k)    measure, the ranging link, the estimator's update;
//   decide(k)   the nominal controller, the safety filter, the sample's row and statistics;
//   advance(k)  hold u, integrate the plant over the sample (CVODE), the estimator's prediction.
// A run of one tracker calls the three in turn (sim/closed_loop.cpp); a team
// (sim/team_loop.hpp) fuses its trackers' estimates after every sense and coordinates their
// controllers before every decide. It knows neither the vehicle nor the controllers beyond
// their interfaces.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/communicated_target.hpp"
#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/sim/empirical_gramian.hpp"
#include "obs_track/sim/measurement_history.hpp"
#include "obs_track/sim/range_link.hpp"
#include "obs_track/sim/run_health.hpp"
#include "obs_track/math/gaussian.hpp"

namespace obs_track {

class TrackerLoop {
 public:
  // Builds the tracker's parts (build_parts) and its plant, integrator, streams and links from
  // `scenario` (its noise.seed seeds every stream). `run_start` is when the run's clock started.
  TrackerLoop(const Scenario& scenario, std::chrono::steady_clock::time_point run_start);
  TrackerLoop(const TrackerLoop&) = delete;
  TrackerLoop& operator=(const TrackerLoop&) = delete;

  const RunLabels& labels() const { return result_.labels; }
  long samples() const { return samples_; }

  void sense(long k);
  void decide(long k) {
    choose(k);
    record(k);
  }
  void advance(long k);
  // decide() in two parts, for a team that solves its barriers jointly between them: choose(k)
  // runs the nominal controller and the safety filter (the input the tracker would apply alone);
  // record(k) makes the sample's row and statistics with the input applied.
  void choose(long k);
  void record(long k);
  // The filter's problem of the last choose() (control/joint_solve.hpp); false without one.
  bool joint_part(JointTracker& out) const;
  // The input a joint solve chose instead of the filter's, between choose() and record().
  void override_input(const Eigen::VectorXd& u) { filtered_.u = u; }

  // The row the last decide made (valid until the next decide).
  const SampleRecord& sample() const { return s_; }
  // The tracker's true plant state, its parts (a team reads and fuses through them).
  const Eigen::VectorXd& state() const { return x_; }
  const Vehicle& vehicle() const { return *parts_.vehicle; }
  Estimator& estimator() { return *parts_.estimator; }
  const Estimator& estimator() const { return *parts_.estimator; }
  NominalController& nominal() { return *parts_.nominal; }
  const TargetPath& target() const { return *parts_.target; }
  // The tracker's true horizontal position and velocity at the last sense.
  Eigen::Vector2d position() const { return own_position_; }
  Eigen::Vector2d velocity() const { return own_velocity_; }
  // Where it believes it is and how it moves at the last sense, horizontal and absolute: its
  // navigation, what it shares with its team. A tracker that estimates its own position places
  // it at the target as communicated plus its estimated relative position; one that estimates the
  // target knows its own (the truth).
  Eigen::Vector2d navigated_position() const;
  Eigen::Vector2d navigated_velocity() const;
  // Its true depth at the last sense (Vehicle::depth).
  double depth() const { return own_depth_; }
  // The team's other trackers as this one sees them from now on (the team barriers'); null:
  // alone. The view must outlive the decides that read it.
  void set_team_view(const TeamView* view) { team_view_ = view; }

  // A team's step on its estimator after sample k's update (fusing what it heard, a range to a
  // teammate): applied now, and kept to be applied again when a late range re-runs the estimator
  // through sample k (sim/measurement_history.hpp). Its time counts as the estimation's.
  void apply_step(long k, const MeasurementHistory::Step& step);
  // Time spent outside the run's work (writing its rows): subtracted from the total.
  void add_output_seconds(double seconds) { output_seconds_ += seconds; }
  // The run's statistics; call once, after the last decide.
  RunResult finish();

 private:
  using Clock = std::chrono::steady_clock;
  const Scenario& sc_;
  Clock::time_point run_start_;
  LoopParts parts_;
  double dt_;
  long samples_;
  RunResult result_;
  double output_seconds_ = 0.0;

  std::unique_ptr<Plant> plant_;
  std::unique_ptr<OdeSystem> faulty_plant_;
  std::unique_ptr<CvodeIntegrator> integrator_;
  HealthMonitor health_;
  GaussianStream noise_;
  std::optional<EmpiricalGramianWindow> gramian_;
  std::optional<MetricsAccumulator> metrics_;
  bool has_safety_;
  SampleRecord s_;        // one row object for the run: its vectors keep their storage
  FilterResult filtered_; // filled by the filter at every sample, its storage reused

  RangeLink link_;
  std::vector<RangeArrival> arrivals_;
  Eigen::Index range_index_;
  std::unique_ptr<MeasurementHistory> history_;  // to re-process late ranges, only when one can be late
  CommunicatedTarget communicated_;
  RangeUpdate robust_;
  TargetState estimated_target_;  // the controllers' target under output feedback, its storage kept

  Eigen::VectorXd x_;       // the true plant state
  Eigen::VectorXd y_;       // this sample's measurement, with noise
  Eigen::VectorXd y_true_;  // and without
  Feedback true_feedback_;  // the controllers' view of the true state at each sample
  // What choose() saw and chose, for record() and a joint solve.
  Feedback feedback_;
  InputBox box_;
  Eigen::VectorXd u_nominal_;
  // What sense() found, for decide().
  double t_ = 0.0;
  TargetState target_, known_;
  RelativeKinematics truth_;
  Eigen::Vector2d own_position_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d own_velocity_ = Eigen::Vector2d::Zero();
  double own_depth_ = 0.0;
  const TeamView* team_view_ = nullptr;
  double true_range_ = 0.0;
  int target_messages_ = 0, rejected_ = 0;
  PingEvent ping_;
};

}  // namespace obs_track
