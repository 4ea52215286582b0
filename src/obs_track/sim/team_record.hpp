#pragma once
// What a team's run produces (docs/model/teams.md, "Outputs"): each tracker's rows and
// statistics as a tracker alone would have them, and the team's own row per sample and its
// statistics.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/run_record.hpp"

namespace obs_track {

struct TeamSample {
  double t = 0.0;
  Eigen::Vector2d target_position = Eigen::Vector2d::Zero();
  double separation_min = 0.0;  // m, the least distance between two trackers (NaN for one)
  // The link at this sample: messages broadcast, copies delivered and lost, bytes sent.
  int messages_sent = 0, messages_delivered = 0, messages_lost = 0;
  long bytes_sent = 0;
  double target_err_mean = 0.0;   // the mean over the trackers of their target_err
  double pursuit_err_mean = 0.0;  // and of their pursuit_err
  double est_err_mean = 0.0;      // and of their estimates' error of their relative positions
  int inter_tracker_ranges = 0;   // ranges between trackers fused at this sample
};

struct TeamLabels {
  std::vector<RunLabels> trackers;
  std::string estimation, fusion;
};

// Where a team's rows go as the loop makes them (as SampleSink for one tracker).
class TeamSink {
 public:
  virtual ~TeamSink() = default;
  virtual void begin(const TeamLabels& /*labels*/) {}
  // Every sample, in order: the team's row and each tracker's (valid only during the call).
  virtual void add(const TeamSample& team, const std::vector<const SampleRecord*>& trackers) = 0;
};

class DiscardingTeamSink final : public TeamSink {
 public:
  void add(const TeamSample&, const std::vector<const SampleRecord*>&) override {}
};

// The team's statistics (the summary's team columns).
struct TeamMetrics {
  double trackers = 0;
  // Over the trackers: the mean of their target_err_mean_m, target_err_final_m and
  // pursuit_err_mean_m (docs/model/scores.md), and the worst tracker's target_err_mean_m.
  double target_err_mean_m = 0, target_err_final_m = 0, pursuit_err_mean_m = 0, target_err_worst_m = 0;
  double nees_mean = 0;  // the mean of the trackers' NEES means
  double messages_sent = 0, messages_delivered = 0, messages_lost = 0, bytes_sent = 0;
  double separation_min_m = 0;  // NaN for one tracker
  // Over the trackers: the mean of their est_err_mean_m, and the worst one's.
  double est_err_mean_m = 0, est_err_worst_m = 0;
  double nees_pos_mean = 0;  // the mean of the trackers' relative-position NEES means (2 dof)
  double inter_tracker_ranges = 0;  // ranges between trackers fused over the run
  double wall_time_s = 0;
  // A joint solve of the team's barriers (team.barrier_solve: joint; 0 per tracker): samples
  // where it gave up observability rows (or every row) to find an input, samples where NLopt
  // failed (the trackers' own inputs applied), and its wall time over the run (bench).
  double joint_relaxed_samples = 0, joint_solver_errors = 0, joint_solve_time_s = 0;
};

struct TeamResult {
  TeamLabels labels;
  std::vector<RunResult> trackers;
  TeamMetrics metrics;
};

// Runs a team scenario (Scenario::is_team), handing every sample to `sink`. Throws RunError.
TeamResult run_team(const Scenario& scenario, TeamSink& sink);

// Tracker i's scenario as the team runs it: its entry's, with its noise seed derived from the
// team's (tracker 1 keeps the team's own seed, so a team of one is that tracker's run).
Scenario tracker_scenario(const Scenario& team, std::size_t i);

}  // namespace obs_track
