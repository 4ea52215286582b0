#pragma once
// A team's settings (the `team` section of a scenario with `trackers:`), declared once
// (docs/model/teams.md): how the trackers' estimates of the target are combined, the acoustic
// link their estimates travel over, and the coordination of their places on the circle about
// the target. Each tracker's own settings are a full scenario of their own (the file's top level
// with the tracker's entry over it); which trackers a tracker hears and follows are in its entry.

#include <array>
#include <vector>

#include "obs_track/control/joint_solve_params.hpp"
#include "obs_track/estimation/teammate_range_params.hpp"
#include "obs_track/scenario/key_range.hpp"
#include "obs_track/sim/ranging_params.hpp"

namespace obs_track {

// The most trackers a team has (a bound on the team's work and on its files' widths).
inline constexpr int kMaxTrackers = 64;
// A link message's header: sender, send time, sequence number.
inline constexpr int kTeamMessageHeaderBytes = 8;

// How the team estimates the target: each tracker alone; one filter over every tracker's
// range (the reference: a fusion centre that hears every range at once); or each tracker its
// own filter, fusing the estimates it hears over the link.
enum class TeamEstimation { independent, centralized, distributed };
inline constexpr std::array kTeamEstimations{TeamEstimation::independent, TeamEstimation::centralized,
                                             TeamEstimation::distributed};
constexpr const char* to_string(TeamEstimation e) {
  return e == TeamEstimation::independent ? "independent" : e == TeamEstimation::centralized ? "centralized" : "distributed";
}

// The distributed filter's fusion of a tracker's estimate with those it heard: the average of
// their information (z, Omega) (the reference setup's; it counts shared information twice), or
// covariance intersection (consistent whatever the estimates share).
enum class FusionRule { average, covariance_intersection };
inline constexpr std::array kFusionRules{FusionRule::average, FusionRule::covariance_intersection};
constexpr const char* to_string(FusionRule r) { return r == FusionRule::average ? "average" : "covariance_intersection"; }

// How the team's barriers are solved: each tracker its own filter with the others' last known
// states (each answering for half of every pair's separation), or one problem over every
// tracker's input (control/joint_solve.hpp), in which a pair shares its separation as the inputs
// allow.
enum class BarrierSolve { per_tracker, joint };
inline constexpr std::array kBarrierSolves{BarrierSolve::per_tracker, BarrierSolve::joint};
constexpr const char* to_string(BarrierSolve s) { return s == BarrierSolve::per_tracker ? "per_tracker" : "joint"; }

// How a tracker learns the others' path parameters for the ring law: `ideal`, read from every
// followed tracker as each sample starts (the reference setup's assumption); `link`, carried by
// the estimates' messages (its sender's gamma and rate at sending, two more values in a message)
// and extrapolated by the hearer from the last it heard, gamma_j + rate_j (t - t_sent).
enum class CoordinationSharing { ideal, link };
inline constexpr std::array kCoordinationSharings{CoordinationSharing::ideal, CoordinationSharing::link};
constexpr const char* to_string(CoordinationSharing s) { return s == CoordinationSharing::ideal ? "ideal" : "link"; }

// The team's acoustic link: every tracker broadcasts its estimate on a schedule; each message
// to each hearer is lost or kept on its own (independent or bursty, as the ranging link), and
// arrives after a latency. A message holds the estimate's mean and covariance (its upper
// triangle) and an 8-byte header, in doubles, or in floats when doubles exceed the budget.
struct TeamLinkParams {
  double period = 2.0;      // s, between messages (a whole number of simulation.dt)
  double first_message = 0.0;  // s
  double dropout = 0.0;
  DropoutModel dropout_model = DropoutModel::independent;
  double burst_length = 1.0;  // messages
  double latency = 0.0;       // s, rounded to samples
  double message_budget = 0.0;  // bytes per message; 0: no limit
  // Event-triggered sending: at a scheduled time a tracker sends only when its estimate has moved,
  // in its own covariance's metric, by more than this squared Mahalanobis distance from what its
  // hearers last heard (predicted to now). 0: send at every scheduled time.
  double event_threshold = 0.0;
};

// The coordination of the trackers' path parameters (the ring law): omega_i = omega +
// v_c,i, v_c,i = -gain * sum over the followed trackers j of (gamma_i - gamma_j).
struct CoordinationParams {
  double gain = 0.0;  // 1/s; 0: no coordination
  // even: each tracker's phase on the circle set to 2 pi (i - 1) / N, whatever its entry says.
  bool even_spacing = false;
  CoordinationSharing sharing = CoordinationSharing::ideal;
};

// Ranges between trackers (docs/model/teams.md, "Ranges between trackers"), for the paper's
// problem where each tracker estimates its own position: at the scheduled samples every tracker
// that another ranges broadcasts a ranging message with its estimated position (relative to the
// communicated target), its covariance and its depth; each tracker that ranges it measures the
// message's travel time (one-way ranging on synchronised clocks), so the range and the
// teammate's estimate arrive together, or are lost together.
struct TrackerRangeParams {
  double period = 0.0;        // s; 0: at every sample
  double first_range = 0.0;   // s
  double range_std = 0.5;     // m, the range's noise
  TeammateRangeRule update = TeammateRangeRule::split_covariance_intersection;
  double dropout = 0.0;
  DropoutModel dropout_model = DropoutModel::independent;
  double burst_length = 1.0;  // messages
};
// A ranging message: the 8-byte header, the estimated position (2 values), the upper triangle
// of its covariance (3) and the depth (1), in doubles.
inline constexpr int kTrackerRangeMessageBytes = kTeamMessageHeaderBytes + 8 * 6;

struct TeamParams {
  TeamEstimation estimation = TeamEstimation::independent;
  FusionRule fusion = FusionRule::average;
  BarrierSolve barrier_solve = BarrierSolve::per_tracker;
  JointSolveParams joint;
  TeamLinkParams link;
  CoordinationParams coordination;
  TrackerRangeParams tracker_ranges;
  // Per tracker (0-based in memory; 1-based in the file): whose estimates it fuses and whose path
  // parameter its coordination term reads. Default: the reference setup's ring, tracker i hears
  // i + 1 and follows i - 1 (cyclically).
  std::vector<std::vector<int>> hears, follows;
  // Per tracker: the trackers whose range it measures (default none).
  std::vector<std::vector<int>> ranges_to;
  bool has_tracker_ranges() const {
    for (const auto& r : ranges_to)
      if (!r.empty()) return true;
    return false;
  }
};

template <class Keys>
void declare_keys(Keys& keys, TrackerRangeParams& p) {
  keys.real("period", p.period, KeyRange::non_negative.at_most(1e4, "s"), "s",
            "time between ranging messages (a whole number of simulation.dt); 0: at every sample");
  keys.real("first_range", p.first_range, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "the time of the first ranging message (a whole number of simulation.dt)");
  keys.real("range_std", p.range_std, KeyRange::positive.at_most(1e4, "m"), "m",
            "standard deviation of a range between two trackers (the filters assume it)");
  keys.choice("update", p.update, kTeammateRangeRules,
              "how a tracker's filter takes the teammate's estimate: independent (the plain EKF update, "
              "overconfident once the two have ranged each other) or split_covariance_intersection (consistent "
              "whatever they share)");
  keys.real("dropout", p.dropout, KeyRange::unit_interval, "1",
            "probability that a ranging message to a tracker is lost (its range with it)");
  keys.choice("dropout_model", p.dropout_model, kDropoutModels,
              "independent or bursty (a Gilbert-Elliott chain per pair, mean burst burst_length)");
  keys.real("burst_length", p.burst_length, KeyRange::between(1.0, 1e6, "messages"), "messages",
            "mean length of a run of lost ranging messages (bursty; at least 1)");
}

template <class Keys>
void declare_keys(Keys& keys, TeamLinkParams& p) {
  keys.real("period", p.period, KeyRange::positive.at_most(1e4, "s"), "s",
            "time between a tracker's messages (a whole number of simulation.dt)");
  keys.real("first_message", p.first_message, KeyRange::non_negative.at_most(1e7, "s: as simulation.duration"), "s",
            "the time of the first message (a whole number of simulation.dt)");
  keys.real("dropout", p.dropout, KeyRange::unit_interval, "1", "probability that a message to a hearer is lost");
  keys.choice("dropout_model", p.dropout_model, kDropoutModels,
              "independent or bursty (a Gilbert-Elliott chain per hearer, mean burst burst_length)");
  keys.real("burst_length", p.burst_length, KeyRange::between(1.0, 1e6, "messages"), "messages",
            "mean length of a run of lost messages (bursty; at least 1)");
  keys.real("latency", p.latency, KeyRange::non_negative.at_most(1e4, "s"), "s",
            "from sending to arrival, rounded to samples; the message is predicted to its arrival");
  keys.real("message_budget", p.message_budget, KeyRange::non_negative.at_most(1e6, "bytes"), "bytes",
            "the largest message the link carries (0: no limit): doubles if they fit, else floats, else refused");
  keys.real("event_threshold", p.event_threshold, KeyRange::non_negative.at_most(1e6, "1"), "1",
            "send only when the estimate moved by more than this squared Mahalanobis distance from the last one "
            "sent (0: at every scheduled time)");
}

template <class Keys>
void declare_keys(Keys& keys, TeamParams& p) {
  keys.choice("estimation", p.estimation, kTeamEstimations,
              "independent (each tracker alone), centralized (one filter over every range) or distributed (each "
              "tracker fuses the estimates it hears)");
  keys.choice("fusion", p.fusion, kFusionRules,
              "the distributed filter's rule: average (of the information, the reference setup's) or "
              "covariance_intersection");
  keys.choice("barrier_solve", p.barrier_solve, kBarrierSolves,
              "per_tracker (each tracker's filter with the others' last known states, half of each pair's "
              "separation its own) or joint (one problem over every tracker's input: the pairs' separation shared "
              "as the inputs allow; needs a CBF filter on every tracker and a team barrier)");
  keys.section("joint", "the joint solve of the team's barriers (barrier_solve: joint)",
               [&](auto& k) { declare_keys(k, p.joint); });
  keys.section("link", "the acoustic link the estimates travel over", [&](auto& k) { declare_keys(k, p.link); });
  keys.section("coordination", "the trackers' places on the circle about the target", [&](auto& k) {
    k.real("gain", p.coordination.gain, KeyRange::non_negative.at_most(1e3, "1/s"), "1/s",
           "k_c: omega_i = omega - k_c sum_j (gamma_i - gamma_j) over the followed trackers (0: none)");
    k.boolean("even_spacing", p.coordination.even_spacing,
              "set each tracker's phase to 2 pi (i - 1) / N (a formation spread evenly on the circle)");
    k.choice("sharing", p.coordination.sharing, kCoordinationSharings,
             "how a tracker learns the followed trackers' path parameters: ideal (read at every sample) or link "
             "(carried by the estimates' messages, extrapolated from the last heard; needs estimation distributed)");
  });
  keys.section("tracker_ranges",
               "ranges between trackers that estimate their own positions (each tracker's ranges_to lists whose "
               "range it measures)",
               [&](auto& k) { declare_keys(k, p.tracker_ranges); });
}

}  // namespace obs_track
