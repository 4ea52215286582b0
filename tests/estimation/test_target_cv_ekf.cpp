// The target's constant-velocity EKF (estimation/target_cv_ekf.hpp) and the consistency scores
// (math/chi_square.hpp, sim/metrics.cpp).

#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/estimation/target_cv_ekf.hpp"
#include "obs_track/estimation/target_singer_ekf.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/math/chi_square.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/metrics.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("chi-square quantiles and cdf against tabulated values", "[math][chi_square]") {
  // Tabulated to the digits shown (any statistics table).
  CHECK(chi_square_quantile(0.975, 1) == Approx(5.023886).epsilon(1e-6));
  CHECK(chi_square_quantile(0.025, 1) == Approx(0.000982069).epsilon(1e-5));
  CHECK(chi_square_quantile(0.025, 2) == Approx(0.0506356).epsilon(1e-6));
  CHECK(chi_square_quantile(0.975, 10) == Approx(20.48318).epsilon(1e-6));
  CHECK(chi_square_quantile(0.025, 100) == Approx(74.22193).epsilon(1e-6));
  CHECK(chi_square_quantile(0.975, 18004) == Approx(18376.9).epsilon(1e-4));
  CHECK(chi_square_cdf(chi_square_quantile(0.3, 7.0), 7.0) == Approx(0.3).epsilon(1e-12));
  CHECK(std::isnan(chi_square_quantile(1.5, 2.0)));
}

namespace {

TargetCvParams params() {
  TargetCvParams p;
  p.initial.position = {1.0, 2.0};
  p.initial.velocity = {0.3, -0.1};
  p.initial_variance = {4.0, 9.0, 0.25, 0.5};
  p.process_variance_rate = {0.01, 0.02, 0.001, 0.002};
  p.range_variance = 0.5;
  return p;
}

}  // namespace

TEST_CASE("target_cv: the prediction is F x, F P F^T + dt Q", "[estimation][target_cv]") {
  TargetCvEkf ekf(params(), 0);
  const TargetState none{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  ekf.predict(Eigen::Vector2d::Zero(), 0.5, none, none);
  const Eigen::VectorXd& m = ekf.belief().mean;
  CHECK(m[0] == Approx(1.15));
  CHECK(m[1] == Approx(1.95));
  CHECK(m[2] == 0.3);
  const Eigen::MatrixXd& P = ekf.belief().covariance;
  CHECK(P(0, 0) == Approx(4.0 + 0.25 * 0.25 + 0.5 * 0.01));
  CHECK(P(0, 2) == Approx(0.5 * 0.25));
  CHECK(P(1, 1) == Approx(9.0 + 0.25 * 0.5 + 0.5 * 0.02));
  CHECK(P(3, 3) == Approx(0.5 + 0.5 * 0.002));
}

TEST_CASE("target_cv: a range along x shrinks the x variance only, and the relative position is p - q", "[estimation][target_cv]") {
  TargetCvEkf ekf(params(), 0);
  MeasurementContext c;
  c.own_position = Eigen::Vector2d(11.0, 2.0);  // the tracker 10 m east of the estimate
  c.own_velocity = Eigen::Vector2d(1.0, 0.0);
  Eigen::VectorXd y(1);
  y << 9.0;  // the target 1 m further east than estimated
  ekf.update(y, c);
  const Eigen::MatrixXd& P = ekf.belief().covariance;
  CHECK(P(0, 0) < 4.0);
  CHECK(P(1, 1) == 9.0);
  CHECK(ekf.belief().mean[0] > 1.0);  // moved toward the tracker
  CHECK(ekf.belief().mean[1] == 2.0);
  CHECK(ekf.last_update().dof == 1);
  CHECK(ekf.last_update().nis == Approx(1.0 / (4.0 + 0.5)));
  CHECK((ekf.relative_position() - (c.own_position - ekf.belief().mean.head<2>())).norm() == 0.0);
  // No range at this sample: no update, NIS dof 0.
  c.range.fresh = false;
  const Eigen::VectorXd before = ekf.belief().mean;
  ekf.update(y, c);
  CHECK(ekf.belief().mean == before);
  CHECK(ekf.last_update().dof == 0);
}

// A benign run: the target on a straight line (the model exact), the filter started on the truth
// with the true range variance. Each run's NIS mean should then lie in its chi-square band; the
// NEES of one run is one long correlated draw (with Q near 0 the error is its start carried
// along), so its mean over 10 seeds is judged against the band of the mean of 10 chi-square(4)
// draws, [q(0.025, 40), q(0.975, 40)] / 10 = [2.44, 5.93]. Measured when written: NIS in band on
// 10 of 10 seeds; the NEES mean over seeds 4.41.
TEST_CASE("target_cv on a benign run: NIS within its band, NEES about its 4 degrees of freedom", "[estimation][target_cv][consistency]") {
  const std::vector<std::string> sets = {
      "target.amplitude=[0, 0]", "estimation.target_cv.range_variance=0.25",
      "estimation.target_cv.initial_position=[0, 0]", "estimation.target_cv.initial_velocity=[0, 0.3]",
      "estimation.target_cv.initial_variance=[1, 1, 0.01, 0.01]",
      "estimation.target_cv.process_variance_rate=[1e-8, 1e-8, 1e-9, 1e-9]"};
  int nis_in_band = 0;
  double nees_sum = 0.0;
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    Scenario sc = io::load_scenario(test::source_path("scenarios/localization/one_tracker.yaml"), sets);
    sc.noise.seed = static_cast<std::uint64_t>(seed);
    const RunMetrics m = compute_metrics(run_closed_loop(sc));
    INFO("seed " << seed << ": NIS " << m.nis_mean << " in [" << m.nis_band_low << ", " << m.nis_band_high
                 << "], NEES " << m.nees_mean);
    CHECK(m.range_updates == 226);  // every 2 s over 450 s, t = 0 included
    nis_in_band += m.nis_mean >= m.nis_band_low && m.nis_mean <= m.nis_band_high;
    nees_sum += m.nees_mean;
  }
  const double nees = nees_sum / seeds;
  INFO("NEES mean over seeds " << nees << ", NIS in band on " << nis_in_band << " of " << seeds);
  CHECK(nis_in_band >= 8);
  CHECK(nees >= chi_square_quantile(0.025, 4.0 * seeds) / seeds);
  CHECK(nees <= chi_square_quantile(0.975, 4.0 * seeds) / seeds);
}

TEST_CASE("target_singer: Van Loan's F and Q are Singer's closed forms", "[estimation][target_singer]") {
  TargetSingerParams p;
  p.maneuver_time = 20.0;
  p.acceleration_std = 0.1;
  p.initial.velocity = {0.5, -0.25};
  p.initial_variance = {1e-300, 1e-300, 1e-300, 1e-300, 1e-300, 4.0};  // only a_y uncertain
  TargetSingerEkf ekf(p, 0);
  const TargetState none{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  const double T = 2.0, alpha = 1.0 / 20.0, e = std::exp(-alpha * T);
  ekf.predict(Eigen::Vector2d::Zero(), T, none, none);
  const Eigen::VectorXd& m = ekf.belief().mean;
  CHECK(m[0] == Approx(1.0));
  CHECK(m[1] == Approx(-0.5));
  const Eigen::MatrixXd& P = ekf.belief().covariance;
  // The acceleration's variance: e^2 var + sigma^2 (1 - e^2) (stationary at sigma^2).
  CHECK(P(5, 5) == Approx(e * e * 4.0 + 0.01 * (1.0 - e * e)).epsilon(1e-10));
  CHECK(P(4, 4) == Approx(0.01 * (1.0 - e * e)).epsilon(1e-10));
  // The y position's variance beyond x's (the same Q) is F(q, a)^2 var_a, F(q, a) = (alpha T - 1 + e) / alpha^2.
  const double f_qa = (alpha * T - 1.0 + e) / (alpha * alpha);
  CHECK(P(1, 1) - P(0, 0) == Approx(f_qa * f_qa * 4.0).epsilon(1e-9));
  const double f_va = (1.0 - e) / alpha;
  CHECK(P(3, 3) - P(2, 2) == Approx(f_va * f_va * 4.0).epsilon(1e-9));
  CHECK(ekf.state_names().size() == 6u);
}
