// Ranges between trackers in a team (sim/tracker_ranging.hpp, docs/model/teams.md): sent on
// schedule and counted; a lost message is a range not fused, so with every one lost the team is
// the team without ranges, bit for bit (their draws come from streams of their own); and the
// ranges fix the paper's problem where a lone tracker drifts, split covariance intersection
// without the independent rule's overconfidence.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "obs_track/control/barriers/separation_barrier_params.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/team_record.hpp"
#include "keeping_team_sink.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

using test::KeepingTeamSink;

Scenario ranging_team(double duration, std::uint64_t seed = 1) {
  Scenario sc = io::load_scenario(test::source_path("scenarios/studies/teams/paper_problem_ranges.yaml"));
  sc.simulation.duration = duration;
  sc.noise.seed = seed;
  for (Scenario& t : sc.trackers) {
    t.simulation.duration = duration;
    t.noise.seed = seed;
  }
  return sc;
}

Scenario without_ranges(Scenario sc) {
  for (auto& r : sc.team.ranges_to) r.clear();
  return sc;
}

}  // namespace

TEST_CASE("ranges between trackers: sent on schedule, counted, and a lost one is not fused", "[sim][team]") {
  Scenario sc = ranging_team(60.0);
  sc.team.tracker_ranges.period = 1.0;  // every 5 samples: t = 0, 1, ..., 60
  DiscardingTeamSink discard;
  TeamResult r = run_team(sc, discard);
  // Three trackers are ranged, each broadcasts 61 messages; six pairs each fuse 61 ranges.
  CHECK(r.metrics.messages_sent == 3 * 61);
  CHECK(r.metrics.bytes_sent == 3 * 61 * kTrackerRangeMessageBytes);
  CHECK(r.metrics.inter_tracker_ranges == 6 * 61);
  CHECK(r.metrics.messages_delivered == 6 * 61);
  sc.team.tracker_ranges.dropout = 0.5;
  r = run_team(sc, discard);
  CHECK(r.metrics.messages_lost + r.metrics.inter_tracker_ranges == 6 * 61);
  // Binomial(366, 0.5): within 4 standard deviations (9.6 each) of 183.
  CHECK(std::abs(r.metrics.messages_lost - 183.0) < 40.0);
}

TEST_CASE("ranges between trackers all lost: the team without ranges, bit for bit", "[sim][team]") {
  Scenario sc = ranging_team(60.0);
  sc.team.tracker_ranges.dropout = 1.0;
  KeepingTeamSink lost, none;
  const TeamResult a = run_team(sc, lost);
  const TeamResult b = run_team(without_ranges(sc), none);
  CHECK(a.metrics.inter_tracker_ranges == 0);
  CHECK(a.metrics.messages_lost == 6 * 301);
  CHECK(b.metrics.messages_sent == 0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < lost.trackers[i].size(); ++k) {
      REQUIRE(lost.trackers[i][k].true_state == none.trackers[i][k].true_state);
      REQUIRE(lost.trackers[i][k].estimate == none.trackers[i][k].estimate);
      REQUIRE(lost.trackers[i][k].measurement == none.trackers[i][k].measurement);
    }
  // And with them: the estimates (and so the paths) move, the range noise does not.
  KeepingTeamSink kept;
  sc.team.tracker_ranges.dropout = 0.0;
  run_team(sc, kept);
  CHECK(kept.trackers[0][1].estimate != none.trackers[0][1].estimate);
  for (std::size_t k = 0; k < kept.trackers[0].size(); k += 50) {
    const SampleRecord& a = kept.trackers[0][k];
    const SampleRecord& b = none.trackers[0][k];
    CHECK(a.measurement[0] - a.true_range == Approx(b.measurement[0] - b.true_range).margin(1e-9));
  }
}

TEST_CASE("ranges between trackers fix the drifting tracker of the paper's problem, split CI the consistent rule",
          "[sim][team]") {
  // Output feedback, no observability barrier, 250 s, seeds 1-5.
  double alone = 0.0, split = 0.0, independent = 0.0, nees_split = 0.0, nees_independent = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    DiscardingTeamSink discard;
    Scenario sc = ranging_team(250.0, seed);
    alone += run_team(without_ranges(sc), discard).metrics.est_err_worst_m / 5.0;
    const TeamResult s = run_team(sc, discard);
    split += s.metrics.est_err_worst_m / 5.0;
    nees_split += s.metrics.nees_pos_mean / 5.0;
    sc.team.tracker_ranges.update = TeammateRangeRule::independent;
    const TeamResult i = run_team(sc, discard);
    independent += i.metrics.est_err_worst_m / 5.0;
    nees_independent += i.metrics.nees_pos_mean / 5.0;
  }
  INFO("worst tracker's mean error: alone " << alone << " m, split CI " << split << " m, independent " << independent
                                            << " m; position NEES split " << nees_split << ", independent "
                                            << nees_independent);
  CHECK(split < 0.1 * alone);
  CHECK(independent < 0.1 * alone);
  CHECK(nees_split < 0.5 * nees_independent);
}

TEST_CASE("under output feedback a tracker sees its teammates where they believe they are, under state feedback "
          "where they are",
          "[sim][team]") {
  // Two unicycles of the paper's problem, the separation barrier on: its value is the least
  // squared distance to a teammate as the tracker's controllers see it, less the bound squared.
  for (FeedbackKind feedback : {FeedbackKind::output, FeedbackKind::state}) {
    INFO("feedback " << to_string(feedback));
    Scenario sc = ranging_team(20.0);
    sc.trackers.resize(2);
    sc.team.ranges_to = {{1}, {0}};
    sc.team.hears.assign(2, {});
    sc.team.follows.assign(2, {});
    for (Scenario& t : sc.trackers) {
      t.feedback = feedback;
      t.filter = FilterKind::cbf;
      t.cbf.barriers.of<SeparationBarrierParams>().enabled = true;
      t.cbf.barriers.of<SeparationBarrierParams>().distance = 5.0;
    }
    KeepingTeamSink sink;
    run_team(sc, sink);
    const std::vector<std::string>& names = sink.labels.trackers.at(0).barrier_names;
    const auto at = std::find(names.begin(), names.end(), "separation");
    REQUIRE(at != names.end());
    const std::size_t slot = static_cast<std::size_t>(at - names.begin());
    double largest_gap = 0.0;
    for (std::size_t k = 0; k < sink.team.size(); k += 10) {
      const SampleRecord& a = sink.trackers[0][k];
      const SampleRecord& b = sink.trackers[1][k];
      // Relative positions: estimated under output feedback, true under state feedback.
      const bool output = feedback == FeedbackKind::output;
      const Eigen::Vector2d mine = output ? a.estimated_relative : a.true_relative;
      const Eigen::Vector2d theirs = output ? b.estimated_relative : b.true_relative;
      const double expected = (mine - theirs).squaredNorm() - 25.0;
      CHECK(a.barriers.at(slot).value == Approx(expected).epsilon(1e-9).margin(1e-9));
      largest_gap = std::max(largest_gap, (b.estimated_relative - b.true_relative).norm());
    }
    CHECK(largest_gap > 0.01);  // the two views differ: the test can tell them apart
  }
}

TEST_CASE("late ranges in a distributed team: once a range has caught up, the estimate of the same range on time",
          "[sim][team][latency]") {
  // State feedback: the controllers do not see the estimates, so both runs move alike. Pings every
  // 2 s arrive 1 s late; the estimates travel at 1 s past each ping (first_message 1), when the
  // late range has arrived: from then until the next ping the team's estimates are the on-time
  // ones to the bit, the fusions before included.
  const std::string path = test::source_path("scenarios/localization/three_trackers.yaml");
  const std::vector<std::string> base{"feedback=state", "team.link.first_message=1", "simulation.duration=60"};
  std::vector<std::string> delayed = base;
  delayed.push_back("ranging.delay=1");
  KeepingTeamSink on_time, late;
  run_team(io::load_scenario(path, base), on_time);
  run_team(io::load_scenario(path, delayed), late);
  REQUIRE(on_time.team.size() == late.team.size());
  int compared = 0, differed = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < on_time.team.size(); ++k) {
      REQUIRE(on_time.trackers[i][k].true_state == late.trackers[i][k].true_state);
      const double d = (on_time.trackers[i][k].estimate - late.trackers[i][k].estimate).cwiseAbs().maxCoeff();
      if (k % 20 >= 10) {
        CHECK(d == 0.0);
        ++compared;
      } else {
        differed += d > 0.0;
      }
    }
  CHECK(compared == 3 * 300);
  CHECK(differed > 3 * 200);
}
