// A team's closed loop (docs/model/teams.md, "Order of a sample"). At each sample:
//   every tracker senses (its range and its own update: a centralized team chains the updates
//   through one estimate); the link delivers what has arrived and the distributed filters fuse;
//   the coordination sets each pursuit law's rate; every tracker decides; the team's row; every
//   tracker advances, with the messages in flight predicted beside it.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Cholesky>

#include "obs_track/estimation/team_fusion.hpp"
#include "obs_track/math/gaussian.hpp"
#include "obs_track/sim/team_link.hpp"
#include "obs_track/control/joint_solve.hpp"
#include "obs_track/sim/team_record.hpp"
#include "obs_track/sim/tracker_ranging.hpp"
#include "obs_track/sim/tracker_loop.hpp"
#include "obs_track/sim/wall_clock.hpp"

namespace obs_track {

namespace {

// Purpose tags of the team's streams: each tracker's seed (tracker 1 keeps the team's), and
// the team link's draws.
constexpr std::uint64_t kTrackerSeedStream = 1000;
constexpr std::uint64_t kTeamLinkStream = 4;
constexpr std::uint64_t kTrackerRangeLossStream = 5, kTrackerRangeNoiseStream = 6;

using Clock = std::chrono::steady_clock;

// A message on its way: the sender's estimate at sending, predicted sample by sample to its
// arrival (the receiver fuses it as of its own time).
struct InFlight {
  int hearer = 0, sender = 0;
  long arrival = 0, sent = 0;
  bool fuses = true, coordinates = false;
  std::unique_ptr<Estimator> estimate;   // what a fusing hearer fuses (none on a path-parameter-only edge)
  double gamma = 0.0, gamma_rate = 0.0;  // the sender's path parameter and rate at sending
};

// What a hearer last heard of a followed tracker's path parameter (coordination over the link).
struct HeardPath {
  bool heard = false;
  long sent = 0;
  double gamma = 0.0, gamma_rate = 0.0;
};

void round_to_floats(Estimator& e) {
  Belief b = e.belief();
  for (Eigen::Index i = 0; i < b.mean.size(); ++i) b.mean[i] = static_cast<float>(b.mean[i]);
  for (Eigen::Index i = 0; i < b.covariance.size(); ++i) b.covariance.data()[i] = static_cast<float>(b.covariance.data()[i]);
  e.replace_belief(b);
}

// The squared Mahalanobis distance of `now` from `reference` in now's covariance.
double divergence(const Belief& now, const Belief& reference) {
  const Eigen::VectorXd d = now.mean - reference.mean;
  return d.dot(now.covariance.ldlt().solve(d));
}

double mean_of(const std::vector<RunResult>& runs, double RunMetrics::*member) {
  double sum = 0.0;
  for (const RunResult& r : runs) sum += r.metrics.*member;
  return sum / static_cast<double>(runs.size());
}

// The worst tracker's: the largest (std::max from the first, as a NaN first stays NaN).
double worst_of(const std::vector<RunResult>& runs, double RunMetrics::*member) {
  double worst = runs.front().metrics.*member;
  for (const RunResult& r : runs) worst = std::max(worst, r.metrics.*member);
  return worst;
}

}  // namespace

Scenario tracker_scenario(const Scenario& team, std::size_t i) {
  Scenario sc = team.trackers.at(i);
  sc.noise.seed = i == 0 ? team.noise.seed : derive_stream_seed(team.noise.seed, kTrackerSeedStream + i);
  return sc;
}

TeamResult run_team(const Scenario& sc, TeamSink& sink) {
  const Clock::time_point run_start = Clock::now();
  const std::size_t n = sc.trackers.size();
  const TeamParams& team = sc.team;
  std::vector<Scenario> scenarios;
  scenarios.reserve(n);  // each loop holds a reference to its scenario
  for (std::size_t i = 0; i < n; ++i) scenarios.push_back(tracker_scenario(sc, i));
  std::vector<std::unique_ptr<TrackerLoop>> loops;
  for (const Scenario& s : scenarios) loops.push_back(std::make_unique<TrackerLoop>(s, run_start));

  TeamResult result;
  result.labels.estimation = to_string(team.estimation);
  result.labels.fusion = to_string(team.fusion);
  for (const auto& loop : loops) result.labels.trackers.push_back(loop->labels());
  double output_seconds = 0.0;
  Clock::time_point t0 = Clock::now();
  sink.begin(result.labels);
  output_seconds += seconds_since(t0);

  const bool distributed = team.estimation == TeamEstimation::distributed;
  const int states = static_cast<int>(loops.front()->estimator().belief().mean.size());
  const bool coordination_over_link = team.coordination.sharing == CoordinationSharing::link;
  TeamLink link(team.link, distributed ? team.hears : std::vector<std::vector<int>>(n),
                distributed && coordination_over_link ? team.follows : std::vector<std::vector<int>>(n), states,
                sc.simulation.dt, derive_stream_seed(sc.noise.seed, kTeamLinkStream));
  TrackerRanging ranging(team.tracker_ranges, team.ranges_to, sc.simulation.dt,
                         derive_stream_seed(sc.noise.seed, kTrackerRangeLossStream),
                         derive_stream_seed(sc.noise.seed, kTrackerRangeNoiseStream));
  const double range_variance = team.tracker_ranges.range_std * team.tracker_ranges.range_std;
  std::vector<TeammateRange> broadcast(n);  // each sender's ranging message, as sent at this sample
  // heard[i][j]: what tracker i last heard of tracker j's path parameter.
  std::vector<std::vector<HeardPath>> heard(n, std::vector<HeardPath>(n));
  std::vector<InFlight> in_flight;
  std::vector<std::unique_ptr<Estimator>> last_sent(n);  // what each tracker's hearers last heard
  std::vector<std::unique_ptr<Estimator>> sent_now(n);
  std::vector<const SampleRecord*> rows(n);
  std::vector<double> gamma(n);
  // Each tracker's view of the others (the team barriers'), refilled at every sample.
  std::vector<TeamView> views(n);
  for (std::size_t i = 0; i < n; ++i) {
    views[i].positions.resize(n - 1);
    views[i].velocities.resize(n - 1);
    loops[i]->set_team_view(&views[i]);
  }
  const bool coordinated = team.coordination.gain > 0.0;
  std::vector<JointTracker> joint(team.barrier_solve == BarrierSolve::joint ? n : 0);
  JointSolveSettings joint_settings;
  joint_settings.params = team.joint;
  TeamSample ts;
  TeamMetrics& m = result.metrics;
  m.trackers = static_cast<double>(n);
  m.separation_min_m = n > 1 ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd no_input;
  const TargetState no_target{};

  const long samples = loops.front()->samples();
  for (long k = 0; k <= samples; ++k) {
    // Sense; a centralized team's updates run in tracker order through one estimate.
    for (std::size_t i = 0; i < n; ++i) {
      if (team.estimation == TeamEstimation::centralized && i > 0)
        loops[i]->estimator().replace_belief(loops[i - 1]->estimator().belief());
      loops[i]->sense(k);
    }
    if (team.estimation == TeamEstimation::centralized) {
      for (std::size_t i = 0; i + 1 < n; ++i) loops[i]->estimator().replace_belief(loops[n - 1]->estimator().belief());
    }
    ts = TeamSample{};
    ts.t = static_cast<double>(k) * sc.simulation.dt;
    if (ranging.scheduled(k)) {
      // Ranges between trackers: every ranged tracker's message holds its estimate after its own
      // update (all taken before any is updated with a teammate's range, so the order of the
      // trackers changes nothing); each ranger updates with its pairs in turn.
      for (int j : ranging.senders()) {
        const Estimator& e = loops[static_cast<std::size_t>(j)]->estimator();
        broadcast[static_cast<std::size_t>(j)].teammate_relative = e.relative_position();
        broadcast[static_cast<std::size_t>(j)].teammate_covariance = e.relative_position_covariance();
        ++ts.messages_sent;
        ts.bytes_sent += kTrackerRangeMessageBytes;
      }
      const std::vector<TrackerRangeDraw>& draws = ranging.draw();
      for (std::size_t e = 0; e < draws.size(); ++e) {
        if (draws[e].lost) {
          ++ts.messages_lost;
          continue;
        }
        const TrackerRangePair& pair = ranging.pairs()[e];
        TrackerLoop& ranger = *loops[static_cast<std::size_t>(pair.ranger)];
        const TrackerLoop& ranged = *loops[static_cast<std::size_t>(pair.ranged)];
        TeammateRange r = broadcast[static_cast<std::size_t>(pair.ranged)];
        r.depth_offset = ranger.depth() - ranged.depth();
        const double true_range =
            std::sqrt((ranger.position() - ranged.position()).squaredNorm() + r.depth_offset * r.depth_offset);
        r.range = true_range + team.tracker_ranges.range_std * draws[e].noise;
        r.variance = range_variance;
        r.rule = team.tracker_ranges.update;
        ranger.apply_step(k, [r](Estimator& estimator) { estimator.update_teammate_range(r); });
        ++ts.messages_delivered;
        ++ts.inter_tracker_ranges;
      }
    }
    if (distributed) {
      // Send: every tracker's local estimate (after its own update, before fusing).
      if (link.scheduled(k)) {
        const std::vector<char>& lost = link.draw_losses();
        for (std::size_t j = 0; j < n; ++j) {
          sent_now[j].reset();
          Estimator& e = loops[j]->estimator();
          const bool send = team.link.event_threshold <= 0.0 || !last_sent[j] ||
                            divergence(e.belief(), last_sent[j]->belief()) > team.link.event_threshold;
          if (!send) continue;
          sent_now[j] = e.clone();
          if (link.in_floats()) round_to_floats(*sent_now[j]);
          last_sent[j] = sent_now[j]->clone();
          ++ts.messages_sent;
          ts.bytes_sent += link.message_bytes();
        }
        const std::vector<TeamEdge>& edges = link.edges();
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const std::unique_ptr<Estimator>& message = sent_now[static_cast<std::size_t>(edges[e].sender)];
          if (!message) continue;
          if (lost[e]) {
            ++ts.messages_lost;
            continue;
          }
          const NominalController& sender = loops[static_cast<std::size_t>(edges[e].sender)]->nominal();
          in_flight.push_back({edges[e].hearer, edges[e].sender, k + link.latency(), k, edges[e].fuses,
                               edges[e].coordinates, edges[e].fuses ? message->clone() : nullptr,
                               sender.path_parameter().value_or(0.0),
                               sender.path_rate().value_or(0.0)});
        }
      }
      // Deliver and fuse: each hearer its own estimate with every message arriving now.
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<Belief> arrived;  // kept by the step: a re-run fuses what was heard then
        for (const InFlight& f : in_flight) {
          if (f.arrival != k || f.hearer != static_cast<int>(i)) continue;
          ++ts.messages_delivered;
          if (f.coordinates) heard[i][static_cast<std::size_t>(f.sender)] = {true, f.sent, f.gamma, f.gamma_rate};
          if (f.fuses) arrived.push_back(f.estimate->belief());
        }
        if (arrived.empty()) continue;
        loops[i]->apply_step(k, [arrived = std::move(arrived), rule = team.fusion](Estimator& estimator) {
          std::vector<const Belief*> fusing{&estimator.belief()};
          for (const Belief& b : arrived) fusing.push_back(&b);
          estimator.replace_belief(rule == FusionRule::average ? average_information(fusing)
                                                               : covariance_intersection(fusing));
        });
      }
      std::erase_if(in_flight, [k](const InFlight& f) { return f.arrival == k; });
    }
    // Coordinate: every tracker's path parameter as the sample starts, then the ring law.
    if (coordinated) {
      for (std::size_t i = 0; i < n; ++i) gamma[i] = loops[i]->nominal().path_parameter().value_or(0.0);
      for (std::size_t i = 0; i < n; ++i) {
        double sum = 0.0;
        for (int j : team.follows[i]) {
          if (!coordination_over_link) {
            sum += gamma[i] - gamma[static_cast<std::size_t>(j)];
            continue;
          }
          // The last heard, extrapolated at its rate; a tracker not heard yet is left out.
          const HeardPath& h = heard[i][static_cast<std::size_t>(j)];
          if (h.heard) sum += gamma[i] - (h.gamma + h.gamma_rate * static_cast<double>(k - h.sent) * sc.simulation.dt);
        }
        loops[i]->nominal().set_rate_correction(-team.coordination.gain * sum);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t slot = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        // As tracker i's controllers see the world: the truth under state feedback, the others'
        // navigation (what they share) under output feedback.
        const bool shared = scenarios[i].feedback == FeedbackKind::output;
        views[i].positions[slot] = shared ? loops[j]->navigated_position() : loops[j]->position();
        views[i].velocities[slot] = shared ? loops[j]->navigated_velocity() : loops[j]->velocity();
        ++slot;
      }
    }
    if (team.barrier_solve == BarrierSolve::joint) {
      // Every tracker's own filter first (its input the joint solve's start), then one problem over
      // every input (control/joint_solve.hpp), then the rows with the inputs applied.
      for (std::size_t i = 0; i < n; ++i) {
        loops[i]->choose(k);
        if (!loops[i]->joint_part(joint[i]))
          throw RunError("team.barrier_solve: joint: tracker " + std::to_string(i + 1) + " has no CBF filter");
      }
      const Clock::time_point solve_start = Clock::now();
      const JointOutcome solved = solve_jointly(joint, joint_settings);
      m.joint_solve_time_s += seconds_since(solve_start);
      if (solved.solver_error) ++m.joint_solver_errors;
      if (solved.stage != JointStage::all_hard) ++m.joint_relaxed_samples;
      for (std::size_t i = 0; i < n; ++i) {
        loops[i]->override_input(solved.u[i]);
        loops[i]->record(k);
        rows[i] = &loops[i]->sample();
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        loops[i]->decide(k);
        rows[i] = &loops[i]->sample();
      }
    }
    // The team's row.
    ts.target_position = rows.front()->target_position;
    double err = 0.0, pursuit = 0.0, own = 0.0;
    for (const SampleRecord* r : rows) {
      err += r->target_err;
      pursuit += r->pursuit_err;
      own += r->est_err();
    }
    ts.target_err_mean = err / static_cast<double>(n);
    ts.pursuit_err_mean = pursuit / static_cast<double>(n);
    ts.est_err_mean = own / static_cast<double>(n);
    ts.separation_min = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < i; ++j) {
        const double d = (loops[i]->position() - loops[j]->position()).norm();
        ts.separation_min = std::isnan(ts.separation_min) ? d : std::min(ts.separation_min, d);
      }
    if (n > 1) m.separation_min_m = std::min(m.separation_min_m, ts.separation_min);
    m.messages_sent += ts.messages_sent;
    m.messages_delivered += ts.messages_delivered;
    m.messages_lost += ts.messages_lost;
    m.bytes_sent += static_cast<double>(ts.bytes_sent);
    m.inter_tracker_ranges += ts.inter_tracker_ranges;
    t0 = Clock::now();
    sink.add(ts, rows);
    output_seconds += seconds_since(t0);
    if (k == samples) break;

    for (const auto& loop : loops) loop->advance(k);
    // The messages in flight and the hearers' last-heard references move with the target's model.
    const double dt = sc.simulation.dt;
    for (InFlight& f : in_flight)
      if (f.estimate) f.estimate->predict(no_input, dt, no_target, no_target);
    for (auto& e : last_sent)
      if (e) e->predict(no_input, dt, no_target, no_target);
  }
  for (const auto& loop : loops) {
    loop->add_output_seconds(output_seconds);
    result.trackers.push_back(loop->finish());
  }
  m.target_err_mean_m = mean_of(result.trackers, &RunMetrics::target_err_mean_m);
  m.target_err_final_m = mean_of(result.trackers, &RunMetrics::target_err_final_m);
  m.pursuit_err_mean_m = mean_of(result.trackers, &RunMetrics::pursuit_err_mean_m);
  m.nees_mean = mean_of(result.trackers, &RunMetrics::nees_mean);
  m.est_err_mean_m = mean_of(result.trackers, &RunMetrics::est_err_mean_m);
  m.nees_pos_mean = mean_of(result.trackers, &RunMetrics::nees_pos_mean);
  m.est_err_worst_m = worst_of(result.trackers, &RunMetrics::est_err_mean_m);
  m.target_err_worst_m = worst_of(result.trackers, &RunMetrics::target_err_mean_m);
  m.wall_time_s = seconds_since(run_start) - output_seconds;
  return result;
}

}  // namespace obs_track
