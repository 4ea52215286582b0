// A team's closed loop (sim/team_record.hpp): a team of one is its tracker's run, bit for bit;
// the centralized filter is one estimate; the distributed filters fuse what the link delivers;
// the link counts what it sends, loses and delivers.

#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/estimation/team_fusion.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/team_record.hpp"
#include "keeping_team_sink.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

using test::KeepingTeamSink;

Scenario three(double duration = 60.0) {
  Scenario sc = io::load_scenario(test::source_path("scenarios/localization/three_trackers.yaml"));
  for (Scenario& t : sc.trackers) t.simulation.duration = duration;
  sc.simulation.duration = duration;
  return sc;
}

Belief belief(Eigen::Vector2d mean, Eigen::Matrix2d covariance) { return {mean, covariance}; }

}  // namespace

TEST_CASE("a team of one tracker is that tracker's run, bit for bit", "[sim][team]") {
  Scenario sc = three(250.0);  // beyond scores.settle_time: the target error's mean is a number
  sc.trackers.resize(1);
  sc.team.hears.assign(1, {});
  sc.team.follows.assign(1, {});
  sc.team.estimation = TeamEstimation::independent;
  sc.team.coordination.gain = 0.0;
  KeepingTeamSink sink;
  const TeamResult team = run_team(sc, sink);
  const RunRecord alone = run_closed_loop(tracker_scenario(sc, 0));
  REQUIRE(sink.trackers.at(0).size() == alone.samples.size());
  for (std::size_t k = 0; k < alone.samples.size(); ++k) {
    const SampleRecord& a = alone.samples[k];
    const SampleRecord& b = sink.trackers[0][k];
    REQUIRE(a.true_state == b.true_state);
    REQUIRE(a.estimate == b.estimate);
    REQUIRE(a.u == b.u);
    REQUIRE((a.target_err == b.target_err));
  }
  CHECK(team.metrics.target_err_mean_m == compute_metrics(alone).target_err_mean_m);
  CHECK(std::isnan(team.metrics.separation_min_m));
}

TEST_CASE("a team's run is deterministic, and its trackers' noise streams are their own", "[sim][team]") {
  const Scenario sc = three();
  KeepingTeamSink a, b;
  run_team(sc, a);
  run_team(sc, b);
  REQUIRE(a.trackers.size() == 3);
  for (std::size_t k = 0; k < a.team.size(); ++k) {
    REQUIRE(a.team[k].target_err_mean == b.team[k].target_err_mean);
    REQUIRE(a.trackers[2][k].estimate == b.trackers[2][k].estimate);
  }
  // Different trackers, different range noise: the measured minus the true range differs.
  const double n1 = a.trackers[0][5].measurement[0] - a.trackers[0][5].true_range;
  const double n2 = a.trackers[1][5].measurement[0] - a.trackers[1][5].true_range;
  CHECK(n1 != n2);
  CHECK(tracker_scenario(sc, 0).noise.seed == sc.noise.seed);
  CHECK(tracker_scenario(sc, 1).noise.seed != tracker_scenario(sc, 2).noise.seed);
}

TEST_CASE("the centralized filter is one estimate, the independent ones are not", "[sim][team]") {
  Scenario sc = three();
  sc.team.estimation = TeamEstimation::centralized;
  KeepingTeamSink central;
  run_team(sc, central);
  for (std::size_t k = 0; k < central.team.size(); k += 37) {
    REQUIRE(central.trackers[0][k].estimate == central.trackers[1][k].estimate);
    REQUIRE(central.trackers[1][k].estimate == central.trackers[2][k].estimate);
  }
  sc.team.estimation = TeamEstimation::independent;
  KeepingTeamSink alone;
  const TeamResult r = run_team(sc, alone);
  CHECK(alone.trackers[0].back().estimate != alone.trackers[1].back().estimate);
  CHECK(r.metrics.messages_sent == 0);
}

TEST_CASE("the distributed link sends on schedule, loses and delivers what it says", "[sim][team]") {
  Scenario sc = three(100.0);
  KeepingTeamSink sink;
  TeamResult r = run_team(sc, sink);
  // Every 2 s from t = 0 over 100 s: 51 broadcasts per tracker, each heard by one neighbour.
  CHECK(r.metrics.messages_sent == 3 * 51);
  CHECK(r.metrics.messages_delivered == 3 * 51);
  CHECK(r.metrics.bytes_sent == 3 * 51 * (8 + 8 * 14));
  sc.team.link.message_budget = 100;  // doubles (120 bytes) do not fit; floats (64) do
  r = run_team(sc, sink);
  CHECK(r.metrics.bytes_sent == 3 * 51 * (8 + 4 * 14));
  sc.team.link.dropout = 0.5;
  r = run_team(sc, sink);
  CHECK(r.metrics.messages_lost + r.metrics.messages_delivered == 3 * 51);
  // Binomial(153, 0.5): within 4 standard deviations (6.2 each) of 76.5.
  CHECK(std::abs(r.metrics.messages_lost - 76.5) < 25.0);
  // Event-triggered: an estimate that hardly moves between messages is not sent again.
  sc.team.link.dropout = 0.0;
  sc.team.link.event_threshold = 50.0;
  r = run_team(sc, sink);
  CHECK(r.metrics.messages_sent < 3 * 51);
  CHECK(r.metrics.messages_sent >= 3);  // the first of each is always sent
}

TEST_CASE("latency: a message is predicted to its arrival and fused then", "[sim][team]") {
  Scenario sc = three(20.0);
  sc.team.link.latency = 1.0;
  KeepingTeamSink sink;
  run_team(sc, sink);
  // Sent at t = 0, 2, ...; delivered 1 s later.
  CHECK(sink.team[0].messages_sent == 3);
  CHECK(sink.team[0].messages_delivered == 0);
  CHECK(sink.team[10].messages_delivered == 3);
}

TEST_CASE("average fusion is the information mean; covariance intersection stays consistent", "[estimation][team]") {
  const Belief a = belief({1, 0}, Eigen::Vector2d(1, 4).asDiagonal());
  const Belief b = belief({0, 2}, Eigen::Vector2d(4, 1).asDiagonal());
  const Belief avg = average_information({&a, &b});
  // Omega = (diag(1, 1/4) + diag(1/4, 1)) / 2 = diag(5/8, 5/8); z = (1, 0) / 2 + (0, 2) / 2.
  CHECK(avg.covariance(0, 0) == Approx(1.6));
  CHECK(avg.covariance(1, 1) == Approx(1.6));
  CHECK(avg.mean[0] == Approx(0.5 * 1.6));
  CHECK(avg.mean[1] == Approx(1.0 * 1.6));
  // The same estimate twice: both rules return it.
  const Belief same = average_information({&a, &a});
  CHECK(same.mean.isApprox(a.mean));
  CHECK(same.covariance.isApprox(a.covariance));
  const Belief ci_same = covariance_intersection({&a, &a});
  CHECK(ci_same.covariance.isApprox(a.covariance));
  // Symmetric estimates: w = 1/2, and the intersection's covariance contains both's fused
  // error whatever their correlation: P_ci >= the average's P / 2 ... here P_ci = 2 * P_avg / 2.
  const double w = covariance_intersection_weight(a, b);
  CHECK(w == Approx(0.5).margin(1e-6));
  const Belief ci = covariance_intersection({&a, &b});
  CHECK(ci.covariance.isApprox(avg.covariance, 1e-6));
  // One estimate holding everything the other has: all weight on it.
  const Belief sharp = belief({0, 0}, Eigen::Vector2d(0.1, 0.1).asDiagonal());
  const Belief vague = belief({0, 0}, Eigen::Vector2d(10, 10).asDiagonal());
  CHECK(covariance_intersection_weight(sharp, vague) == Approx(1.0));
}

namespace {

// How far the trackers are from a third of a turn apart about the true target at sample k: the
// largest |angle between ring neighbours - 2 pi / 3| (rad), the angles of their true relative
// positions.
double spacing_error(const KeepingTeamSink& sink, std::size_t k) {
  const double third = 2.0 * std::acos(-1.0) / 3.0;
  double worst = 0.0;
  const std::size_t n = sink.trackers.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = sink.trackers[i][k].true_relative, b = sink.trackers[(i + 1) % n][k].true_relative;
    const double gap = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));  // from i to i + 1, (-pi, pi]
    worst = std::max(worst, std::fabs(std::fabs(gap) - third));
  }
  return worst;
}

}  // namespace

TEST_CASE("coordination over a perfect link is the ideal sharing, bit for bit", "[sim][team]") {
  // A message at every sample, none lost or late: each hearer extrapolates over no time, so the
  // ring law reads what the ideal sharing reads; only the messages' size differs (gamma and rate).
  Scenario ideal = three(30.0);
  ideal.team.link.period = ideal.simulation.dt;
  Scenario linked = ideal;
  linked.team.coordination.sharing = CoordinationSharing::link;
  REQUIRE(ideal.team.coordination.gain > 0.0);
  KeepingTeamSink a, b;
  const TeamResult ra = run_team(ideal, a);
  const TeamResult rb = run_team(linked, b);
  REQUIRE(a.trackers.size() == b.trackers.size());
  for (std::size_t i = 0; i < a.trackers.size(); ++i)
    for (std::size_t k = 0; k < a.trackers[i].size(); ++k) {
      REQUIRE(a.trackers[i][k].true_state == b.trackers[i][k].true_state);
      REQUIRE(a.trackers[i][k].u == b.trackers[i][k].u);
    }
  CHECK(ra.metrics.messages_sent == rb.metrics.messages_sent);
  // The follows ring differs from the hears ring: each message also reaches the tracker that
  // follows its sender.
  CHECK(rb.metrics.messages_delivered == 2 * ra.metrics.messages_delivered);
  CHECK(rb.metrics.bytes_sent == ra.metrics.bytes_sent + 16.0 * ra.metrics.messages_sent);
}

TEST_CASE("coordination over the setup's 2 s link still spreads the trackers a third of a turn apart", "[sim][team]") {
  Scenario ideal = three(450.0);
  Scenario linked = ideal, late = ideal, none = ideal;
  linked.team.coordination.sharing = CoordinationSharing::link;
  late.team.coordination.sharing = CoordinationSharing::link;
  late.team.link.latency = 1.0;
  late.team.link.dropout = 0.3;
  none.team.coordination.gain = 0.0;
  KeepingTeamSink a, b, c, d;
  run_team(ideal, a);
  run_team(linked, b);
  run_team(late, c);
  run_team(none, d);
  const std::size_t end = a.team.size() - 1;
  INFO("spacing error at 450 s: ideal " << spacing_error(a, end) << ", link " << spacing_error(b, end)
                                        << ", late and lossy link " << spacing_error(c, end) << ", uncoordinated "
                                        << spacing_error(d, end));
  CHECK(spacing_error(b, end) < 0.2);
  CHECK(spacing_error(c, end) < 0.2);
  CHECK(spacing_error(d, end) > 2.0 * spacing_error(b, end));
  // The path parameters travel only with messages: a lossy, late link is not the ideal run.
  CHECK(c.trackers[1][end].true_state != a.trackers[1][end].true_state);
}
