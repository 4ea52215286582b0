// The per-run numerical health checks: each violation, injected, is recorded (never thrown) and
// reaches the summary's health_* columns; the paper's runs are healthy.

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/run_health.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

FilterResult solved(double residual, double scale, FilterStatus status = FilterStatus::active) {
  FilterResult r;
  r.status = status;
  r.residual = residual;
  r.residual_scale = scale;
  return r;
}

double column(const RunMetrics& m, const std::string& name) {
  for (const MetricColumn& c : metric_columns())
    if (name == c.name) return c.of(m);
  FAIL("no column " << name);
  return 0.0;
}

}  // namespace

TEST_CASE("symmetric positive definite: finite, symmetric and with a Cholesky factor", "[health]") {
  Eigen::Matrix2d P;
  P << 2.0, 0.5, 0.5, 1.0;
  CHECK(symmetric_positive_definite(P));
  Eigen::Matrix2d indefinite = P;
  indefinite(1, 1) = -1.0;
  CHECK_FALSE(symmetric_positive_definite(indefinite));
  Eigen::Matrix2d skew = P;
  skew(0, 1) += 1e-6;  // far above rounding, below any threshold on the diagonal
  CHECK_FALSE(symmetric_positive_definite(skew));
  Eigen::Matrix2d nan = P;
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(symmetric_positive_definite(nan));
  CHECK_FALSE(symmetric_positive_definite(Eigen::Matrix2d::Zero()));  // semi-definite is a failure too
}

TEST_CASE("symmetric positive definite at 2 and 4 rows: Eigen's LLT verdict, near the boundary too", "[health]") {
  // The fast check decides only where every pivot is clearly positive; compare it with Eigen's
  // verdict on matrices whose least eigenvalue is spread from clearly negative to clearly
  // positive through 0 (about half of each kind, many within rounding of 0).
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int disagreeing = 0, positive = 0, cases = 0;
  for (int n : {2, 4})
    for (int c = 0; c < 20000; ++c) {
      Eigen::MatrixXd A(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) A(i, j) = unit(rng);
      Eigen::MatrixXd P = A * A.transpose();
      const double least = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues()[0];
      const double shift = std::pow(10.0, -16.0 + 14.0 * std::abs(unit(rng))) * (unit(rng) > 0 ? 1.0 : -1.0);
      P -= (least - shift) * Eigen::MatrixXd::Identity(n, n);
      P *= std::pow(10.0, 6.0 * unit(rng));
      P = 0.5 * (P + P.transpose()).eval();
      const bool eigen = Eigen::LLT<Eigen::MatrixXd>(P).info() == Eigen::Success;
      if (symmetric_positive_definite(P) != eigen) ++disagreeing;
      positive += eigen ? 1 : 0;
      ++cases;
    }
  CHECK(disagreeing == 0);
  CHECK(positive > cases / 4);
  CHECK(positive < 3 * cases / 4);
}

TEST_CASE("a covariance failure is counted once per sample, with the first step", "[health]") {
  HealthMonitor monitor;
  const Eigen::Matrix2d good = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d bad = -Eigen::Matrix2d::Identity();
  monitor.check_covariance(good, 0);
  monitor.check_covariance(bad, 7);  // after the update ...
  monitor.check_covariance(bad, 7);  // ... and after the predict of the same sample
  monitor.check_covariance(bad, 9);
  CHECK(monitor.health().covariance_failures == 2);
  CHECK(monitor.health().first_covariance_failure_step == 7);
  CHECK_FALSE(monitor.health().ok());
}

TEST_CASE("the barrier is judged only where the filter says it solved, relative to the constraint's size", "[health]") {
  HealthMonitor monitor;
  monitor.check_barrier(solved(-1e-12, 1.0));                            // rounding: fine
  monitor.check_barrier(solved(-5.0, 1.0, FilterStatus::infeasible));    // infeasible: not claimed solved
  monitor.check_barrier(solved(-5.0, 1.0, FilterStatus::off));
  CHECK(monitor.health().barrier_violations == 0);
  CHECK(monitor.health().ok());
  monitor.check_barrier(solved(-1e-3, 100.0, FilterStatus::inactive));  // -1e-5 relative: a violation
  monitor.check_barrier(solved(std::numeric_limits<double>::quiet_NaN(), 1.0));
  CHECK(monitor.health().barrier_violations == 2);
  CHECK(monitor.health().barrier_residual_min == Approx(-1e-5));
  CHECK_FALSE(monitor.health().ok());
}

TEST_CASE("rotation drift is recorded at its maximum and fails beyond the tolerance", "[health]") {
  HealthMonitor monitor;
  monitor.check_rotation(1e-12);
  monitor.check_rotation(3e-11);
  CHECK(monitor.health().rotation_drift_max == 3e-11);
  CHECK(monitor.health().ok());
  monitor.check_rotation(1e-3);
  CHECK_FALSE(monitor.health().ok());
}

TEST_CASE("a violation reaches the summary's health columns and the run still finishes", "[health]") {
  RunRecord record;
  record.samples.resize(3);
  record.health.covariance_failures = 4;
  record.health.first_covariance_failure_step = 17;
  record.health.barrier_violations = 2;
  record.health.barrier_residual_min = -0.25;
  record.health.rotation_drift_max = 1e-3;
  const RunMetrics m = compute_metrics(record);
  CHECK(column(m, "health_ok") == 0.0);
  CHECK(column(m, "health_covariance_failures") == 4.0);
  CHECK(column(m, "health_first_covariance_failure_step") == 17.0);
  CHECK(column(m, "health_barrier_violations") == 2.0);
  CHECK(column(m, "health_barrier_residual_min") == -0.25);
  CHECK(column(m, "health_rotation_drift_max") == 1e-3);
  const std::string header = io::summary_csv_header();
  CHECK(header.find(",health_ok,health_covariance_failures,health_first_covariance_failure_step,"
                    "health_barrier_violations,health_barrier_residual_min,health_rotation_drift_max") != std::string::npos);
}

TEST_CASE("the paper's runs are healthy, and the glider's rotation drift is measured, not assumed", "[health]") {
  for (const char* path : {"scenarios/paper/table1/output_cbf.yaml", "scenarios/paper/table1/output_nocbf.yaml",
                           "scenarios/paper/table2/output_cbf.yaml"}) {
    INFO(path);
    Scenario sc = io::load_scenario(test::source_path(path));
    sc.simulation.duration = 50.0;
    const RunRecord record = run_closed_loop(sc);
    const RunHealth& h = record.health;
    CHECK(h.covariance_failures == 0);
    CHECK(h.first_covariance_failure_step == -1);
    CHECK(h.barrier_violations == 0);
    CHECK(h.barrier_residual_min >= -health::kBarrierTolerance);
    CHECK(h.ok());
    if (sc.vehicle == VehicleKind::glider) {
      CHECK(h.rotation_drift_max > 0.0);  // integration does drift R off SO(3) ...
      CHECK(h.rotation_drift_max < 1e-8);  // ... by about the integrator's tolerance
    } else {
      CHECK(h.rotation_drift_max == 0.0);
    }
  }
}
