// The ranging link (sim/range_link.hpp), the re-processing of late ranges
// (sim/measurement_history.hpp) and the robust range update (estimation/kalman.hpp).

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "obs_track/estimation/kalman.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/communicated_target.hpp"
#include "obs_track/sim/range_link.hpp"
#include "obs_track/targets/circle.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

struct LinkRun {
  std::vector<long> pings, lost, multipath;
  std::vector<RangeArrival> arrived;
  std::vector<long> arrived_at;
};

LinkRun run_link(const RangingParams& p, double dt, long samples, std::uint64_t seed = 7) {
  RangeLink link(p, dt, seed);
  LinkRun r;
  std::vector<RangeArrival> arrivals;
  for (long k = 0; k < samples; ++k) {
    double measured = 100.0 + 0.001 * static_cast<double>(k);
    const PingEvent e = link.at(k, 100.0, measured, arrivals);
    if (e.sent) r.pings.push_back(k);
    if (e.lost) r.lost.push_back(k);
    if (e.multipath) r.multipath.push_back(k);
    for (const RangeArrival& a : arrivals) {
      r.arrived.push_back(a);
      r.arrived_at.push_back(k);
    }
  }
  return r;
}

}  // namespace

TEST_CASE("ranging link: the schedule by sample counts, with jitter within half a period", "[sim][ranging]") {
  RangingParams p;
  p.period = 2.0;
  p.first_ping = 1.0;
  LinkRun r = run_link(p, 0.1, 101);
  REQUIRE(r.pings.size() == 5u);  // t = 1, 3, 5, 7, 9
  for (std::size_t i = 0; i < r.pings.size(); ++i) CHECK(r.pings[i] == 10 + 20 * static_cast<long>(i));
  CHECK(r.arrived.size() == 5u);
  for (std::size_t i = 0; i < r.arrived.size(); ++i) CHECK(r.arrived[i].measured == r.arrived_at[i]);
  p.jitter = 0.5;
  r = run_link(p, 0.1, 20001);
  REQUIRE(r.pings.size() == 1000u);
  bool off_slot = false;
  for (std::size_t i = 0; i < r.pings.size(); ++i) {
    const long slot = 10 + 20 * static_cast<long>(i);
    CHECK(std::abs(r.pings[i] - slot) <= 5);
    off_slot = off_slot || r.pings[i] != slot;
  }
  CHECK(off_slot);
}

TEST_CASE("ranging link: independent and bursty losses at their rate, bursts at their mean length", "[sim][ranging]") {
  RangingParams p;
  p.period = 1.0;
  p.dropout = 0.3;
  const LinkRun independent = run_link(p, 1.0, 40000);
  CHECK(static_cast<double>(independent.lost.size()) / 40000.0 == Approx(0.3).margin(0.01));
  p.dropout_model = DropoutModel::bursty;
  p.burst_length = 4.0;
  const LinkRun bursty = run_link(p, 1.0, 40000);
  CHECK(static_cast<double>(bursty.lost.size()) / 40000.0 == Approx(0.3).margin(0.02));
  // Runs of consecutive losses: their mean length is the burst length (independent: 1 / (1 - p)).
  auto mean_run = [](const std::vector<long>& lost) {
    double runs = 0;
    for (std::size_t i = 0; i < lost.size(); ++i) runs += (i == 0 || lost[i] != lost[i - 1] + 1) ? 1 : 0;
    return static_cast<double>(lost.size()) / runs;
  };
  CHECK(mean_run(bursty.lost) == Approx(4.0).margin(0.25));
  CHECK(mean_run(independent.lost) == Approx(1.0 / 0.7).margin(0.05));
  // A lost ping never arrives.
  CHECK(bursty.arrived.size() + bursty.lost.size() == bursty.pings.size());
}

TEST_CASE("ranging link: delays in whole samples, multipath returns long (bias) or over the reach (uniform)", "[sim][ranging]") {
  RangingParams p;
  p.period = 2.0;
  p.delay = 0.5;
  p.delay_spread = 1.0;
  p.outlier = 0.2;
  const LinkRun r = run_link(p, 0.1, 20000);
  long longest = 0;
  for (std::size_t i = 0; i < r.arrived.size(); ++i) {
    const long d = r.arrived_at[i] - r.arrived[i].measured;
    CHECK(d >= 5);
    CHECK(d <= 15);
    longest = std::max(longest, d);
  }
  CHECK(longest == 15);
  CHECK(static_cast<double>(r.multipath.size()) / static_cast<double>(r.pings.size()) == Approx(0.2).margin(0.03));
  double excess = 0;
  int outliers = 0;
  for (const RangeArrival& a : r.arrived) {
    const double clean = 100.0 + 0.001 * static_cast<double>(a.measured);
    if (a.range != clean) {
      CHECK(a.range > 100.0);  // a longer path
      excess += a.range - 100.0;
      ++outliers;
    }
  }
  REQUIRE(outliers > 100);
  CHECK(excess / outliers == Approx(p.outlier_bias).epsilon(0.15));
  p.outlier_model = OutlierModel::uniform;
  p.outlier_reach = 500.0;
  for (const RangeArrival& a : run_link(p, 0.1, 20000).arrived) {
    CHECK(a.range >= 0.0);
    CHECK(a.range < 500.0);
  }
}

TEST_CASE("a late range re-processed from its sample gives the estimate of the same range on time", "[sim][ranging][latency]") {
  // State feedback: the controller does not see the estimate, so both runs move alike, and the
  // link draws the same (the delay is drawn at every ping whatever its setting). The range of
  // each 2 s ping arrives 1 s late: from then until the next ping nothing else arrives, and the
  // estimate is the on-time one to the bit.
  const std::string path = test::source_path("scenarios/localization/one_tracker.yaml");
  const RunRecord on_time = run_closed_loop(io::load_scenario(path, {"feedback=state"}));
  const RunRecord late = run_closed_loop(io::load_scenario(path, {"feedback=state", "ranging.delay=1"}));
  REQUIRE(on_time.samples.size() == late.samples.size());
  int compared = 0, differed = 0;
  for (std::size_t k = 0; k < on_time.samples.size(); ++k) {
    REQUIRE(on_time.samples[k].true_state == late.samples[k].true_state);
    const bool caught_up = k % 20 >= 10;  // the ping at 20 n arrived at 20 n + 10
    const double d = (on_time.samples[k].estimate - late.samples[k].estimate).cwiseAbs().maxCoeff();
    if (caught_up) {
      CHECK(d == 0.0);
      ++compared;
    } else {
      differed += d > 0.0;
    }
  }
  CHECK(compared == 2250);
  CHECK(differed > 1000);  // while a range is in flight the estimate lacks it
  CHECK(compute_metrics(late).range_updates == 225);  // the last ping arrives after the run
}

TEST_CASE("the gate rejects a range 50 sigma out and keeps a good one; Huber inflates a far one", "[estimation][robust]") {
  Belief b;
  b.mean = Eigen::Vector2d(1.0, 2.0);
  b.covariance = Eigen::Matrix2d::Identity() * 0.5;
  Eigen::MatrixXd H(1, 2);
  H << 1.0, 0.0;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, 0.5);  // S = 1
  RangeUpdate gate;
  gate.gate = 9.0;  // 3 sigma
  Belief far = b;
  const UpdateReport rejected = measurement_update(far, Eigen::VectorXd::Constant(1, 50.0), H, R, gate);
  CHECK(rejected.rejected);
  CHECK(rejected.dof == 0);
  CHECK(far.mean == b.mean);
  Belief good = b;
  const UpdateReport kept = measurement_update(good, Eigen::VectorXd::Constant(1, 1.0), H, R, gate);
  CHECK_FALSE(kept.rejected);
  CHECK(kept.dof == 1);
  CHECK(good.mean[0] == Approx(1.5));
  // Huber at 1.345: a 5-sigma innovation's variance is scaled by 5 / 1.345.
  RangeUpdate huber;
  huber.huber = 1.345;
  Belief h = b, plain = b;
  measurement_update(h, Eigen::VectorXd::Constant(1, 5.0), H, R, huber);
  Eigen::MatrixXd R_scaled = R * (5.0 / 1.345);
  joseph_update(plain, Eigen::VectorXd::Constant(1, 5.0), H, R_scaled);
  CHECK(h.mean[0] == Approx(plain.mean[0]).epsilon(1e-14));
  // Neither: joseph_update to the bit.
  Belief x = b, y = b;
  measurement_update(x, Eigen::VectorXd::Constant(1, 0.7), H, R, RangeUpdate{});
  joseph_update(y, Eigen::VectorXd::Constant(1, 0.7), H, R);
  CHECK(x.mean == y.mean);
  CHECK(x.covariance == y.covariance);
}

// The excess path is exponential with a 20 m mean, against the filter's assumed sigma of 3.2 m
// (R = 10 m^2) and its prediction's: the shorter ones pass a 3-sigma gate, and do little harm.
// Measured when written, seed 1: 52 outliers, 27 rejected, E_loc 293 m plain (the filter is
// dragged off and the pursuit follows it) and 2.44 m gated.
TEST_CASE("with 20 % multipath returns the gate rejects the far ones and keeps the filter on the target", "[sim][robust]") {
  const std::string path = test::source_path("scenarios/localization/one_tracker.yaml");
  const RunMetrics plain = compute_metrics(run_closed_loop(io::load_scenario(path, {"ranging.outlier=0.2"})));
  const RunMetrics gated = compute_metrics(
      run_closed_loop(io::load_scenario(path, {"ranging.outlier=0.2", "estimation.gate_probability=0.9973"})));
  INFO("outliers " << gated.range_outliers << ", rejected " << gated.range_rejected << "; E_loc plain "
                   << plain.target_err_mean_m << ", gated " << gated.target_err_mean_m);
  CHECK(gated.range_outliers == plain.range_outliers);
  CHECK(gated.range_outliers > 20);
  CHECK(plain.range_rejected == 0);
  CHECK(gated.range_rejected >= 0.4 * gated.range_outliers);
  CHECK(gated.range_rejected <= gated.range_outliers + 5);
  CHECK(gated.target_err_mean_m < 0.5 * plain.target_err_mean_m);
}

TEST_CASE("the communicated target: the last message extrapolated at its velocity; the path itself by default", "[sim][target_link]") {
  CircleParams circle;
  const Circle path(circle);
  TargetLinkParams p;
  const CommunicatedTarget exact(p, 0.1, 3, path);
  CHECK(exact.known(1.23).position == path.at(1.23).position);  // the paper's: the path known
  p.period = 2.0;
  p.delay = 0.5;
  CommunicatedTarget link(p, 0.1, 3, path);
  int arrived = 0;
  for (long k = 0; k <= 30; ++k) {
    arrived += link.at(k);
    const double t = 0.1 * static_cast<double>(k);
    // The message of t = 0 arrives at 0.5 s; until then the start is known, as after it.
    const double sent = k >= 25 ? 2.0 : 0.0;
    const TargetState last = path.at(sent);
    const TargetState known = link.known(t);
    CHECK((known.position - (last.position + (t - sent) * last.velocity)).norm() <= 1e-12);
    CHECK(known.velocity == last.velocity);
  }
  CHECK(arrived == 2);
}

TEST_CASE("a target communicated every 2 s: messages counted, the estimate worse than with the path known", "[sim][target_link]") {
  const std::string path = test::source_path("scenarios/paper/table1/output_cbf.yaml");
  const RunMetrics known = compute_metrics(run_closed_loop(io::load_scenario(path)));
  const RunMetrics sparse = compute_metrics(run_closed_loop(io::load_scenario(path, {"target_link.period=2"})));
  CHECK(known.target_messages == 1251);
  CHECK(sparse.target_messages == 126);  // t = 0, 2, ..., 250
  INFO("est_err_mean_m known " << known.est_err_mean_m << ", every 2 s " << sparse.est_err_mean_m);
  CHECK(sparse.est_err_mean_m > known.est_err_mean_m);
}
