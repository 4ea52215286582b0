// The observability-optimising MPC (paper Eq. 23): its AutoDiff gradient, its constraints,
// and, with beta = 1 and a one-step horizon, agreement with the one-step MPC it then equals.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/control/unicycle_observability_mpc.hpp"
#include "obs_track/control/unicycle_one_step_mpc.hpp"
#include "obs_track/vehicles/unicycle.hpp"
#include "regression_support.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

Feedback random_feedback(test::RandomPoints& rng) {
  Feedback fb;
  const double range = rng.uniform(0.3, 5.0), bearing = rng.uniform(-3.14, 3.14);
  fb.state = Eigen::Vector4d(range * std::cos(bearing), range * std::sin(bearing), rng.uniform(-3.14, 3.14),
                             rng.uniform(-0.3, 0.3));
  fb.target.velocity = Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
  return fb;
}

}  // namespace

TEST_CASE("observability MPC gradient matches central differences", "[mpc][observability_mpc]") {
  test::RandomPoints rng(31);
  ObservabilityMpcParams p;
  for (int trial = 0; trial < 50; ++trial) {
    const Feedback fb = random_feedback(rng);
    std::vector<double> z(static_cast<std::size_t>(2 * p.horizon));
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = i % 2 ? rng.uniform(-0.78, 0.78) : rng.uniform(-0.3, 0.3);
    std::vector<double> g;
    const double f = observability_mpc_cost(p, fb, 0.2, z, &g);
    REQUIRE(f == Approx(observability_mpc_cost(p, fb, 0.2, z, nullptr)).epsilon(1e-14));
    for (std::size_t i = 0; i < z.size(); ++i) {
      std::vector<double> zp = z, zm = z;
      zp[i] += 1e-6;
      zm[i] -= 1e-6;
      const double fd = (observability_mpc_cost(p, fb, 0.2, zp, nullptr) - observability_mpc_cost(p, fb, 0.2, zm, nullptr)) / 2e-6;
      REQUIRE(g[i] == Approx(fd).epsilon(1e-5).margin(1e-8));
    }
  }
}

TEST_CASE("observability MPC keeps every predicted speed in bounds", "[mpc][observability_mpc]") {
  test::RandomPoints rng(32);
  Unicycle vehicle{UnicycleParams{}};
  for (int trial = 0; trial < 30; ++trial) {
    Feedback fb = random_feedback(rng);
    fb.state[3] = trial % 2 ? 0.29 : -0.29;  // near the bound: the speed rows matter
    UnicycleObservabilityMpc mpc(ObservabilityMpcParams{}, UnicycleParams{}, 0.2);
    const InputBox box = vehicle.input_box(fb, 0.2);
    const Eigen::VectorXd u = mpc.command(fb, box);
    REQUIRE((u.array() >= box.lower.array()).all());
    REQUIRE((u.array() <= box.upper.array()).all());
    double v = fb.state[3];
    for (std::size_t j = 0; 2 * j < mpc.plan().size(); ++j) {
      v += 0.2 * mpc.plan()[2 * j];
      REQUIRE(std::abs(v) <= 0.3 + 1e-7);
    }
  }
}

TEST_CASE("with beta = 1 and one step the observability MPC is the one-step MPC", "[mpc][observability_mpc]") {
  // Cost dt ||tau_e(t + dt)||^2: the one-step MPC's, which that controller minimises globally.
  test::RandomPoints rng(33);
  Unicycle vehicle{UnicycleParams{}};
  ObservabilityMpcParams p;
  p.horizon = 1;
  p.beta = 1.0;
  p.tolerance = 1e-12;
  UnicycleOneStepMpc one_step(OneStepMpcParams{}, 0.2);
  int equal = 0;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    const Feedback fb = random_feedback(rng);
    const InputBox box = vehicle.input_box(fb, 0.2);
    UnicycleObservabilityMpc mpc(p, UnicycleParams{}, 0.2);
    const Eigen::VectorXd u = mpc.command(fb, box);
    const double mine = observability_mpc_cost(p, fb, 0.2, {u[0], u[1]}, nullptr);
    const double best = 0.2 * one_step.solve(fb, box).cost;
    REQUIRE(mine >= best - 1e-12);  // never below the global optimum
    equal += mine <= best * (1.0 + 1e-6) + 1e-12;
  }
  // SLSQP is a local method started from zero input: it finds the global optimum on most states.
  CHECK(equal >= trials * 8 / 10);
}

// Regression of Table III's unicycle columns: the observability MPC against the CBF under
// output feedback. Golden numbers for seed 1 (tests/golden/table3_seed1.csv, written by
// `obs_track table scenarios/paper/table3/unicycle_observability_mpc.yaml
// scenarios/paper/table1/output_cbf.yaml --seeds 1 -o tests/golden/table3_seed1.csv`), relative
// tolerance 1e-6; and the paper's comparison over seeds 2-4 on the two metrics where it holds
// on (nearly) every seed (seeds 1-100: mean estimation error 97/100, score 100/100; README).

TEST_CASE("Table III unicycle: seed 1 golden and the CBF's advantage", "[regression][table3]") {
  const std::string mpc_path = "scenarios/paper/table3/unicycle_observability_mpc.yaml";
  const std::string cbf_path = "scenarios/paper/table1/output_cbf.yaml";
  test::check_golden("tests/golden/table3_seed1.csv", {mpc_path, cbf_path});

  const Scenario mpc = io::load_scenario(test::source_path(mpc_path));
  std::vector<Scenario> runs;
  const Scenario cbf = io::load_scenario(test::source_path(cbf_path));
  for (std::uint64_t seed = 2; seed <= 4; ++seed) {
    for (const Scenario* s : {&mpc, &cbf}) {
      runs.push_back(*s);
      runs.back().noise.seed = seed;
    }
  }
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  for (std::size_t k = 0; k < out.size(); k += 2) {
    REQUIRE(out[k].metrics.has_value());
    REQUIRE(out[k + 1].metrics.has_value());
    const RunMetrics& o = *out[k].metrics;
    const RunMetrics& c = *out[k + 1].metrics;
    CHECK(c.obs_score_s > o.obs_score_s);
    CHECK(c.est_err_mean_m < o.est_err_mean_m);
  }
}
