// The closed loop end to end: determinism, controller-independent noise, and failures.

#include <catch2/catch.hpp>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

namespace {

Scenario short_scenario(FilterKind filter, FeedbackKind feedback, std::uint64_t seed = 1) {
  Scenario sc;
  sc.simulation.duration = 40.0;
  sc.filter = filter;
  sc.feedback = feedback;
  sc.noise.seed = seed;
  return sc;
}

}  // namespace

TEST_CASE("same scenario and seed give a byte-identical timeseries", "[closed_loop][determinism]") {
  const Scenario sc = short_scenario(FilterKind::cbf, FeedbackKind::output);
  const std::string a = io::timeseries_csv(run_closed_loop(sc));
  const std::string b = io::timeseries_csv(run_closed_loop(sc));
  CHECK(a == b);
  Scenario other = sc;
  other.noise.seed = 2;
  CHECK(io::timeseries_csv(run_closed_loop(other)) != a);
}

TEST_CASE("measurement noise does not depend on the controller", "[closed_loop][determinism]") {
  // The noise of each sample is measurement minus the noise-free measurement of the true state.
  auto noise_of = [](const RunRecord& r) {
    const Vehicle& vehicle = test::fixture_vehicle("unicycle");
    std::vector<Eigen::VectorXd> n;
    for (const SampleRecord& s : r.samples) {
      TargetState tg{s.target_position, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
      n.push_back(s.measurement - vehicle.measure(s.true_state, tg));
    }
    return n;
  };
  const auto a = noise_of(run_closed_loop(short_scenario(FilterKind::none, FeedbackKind::state)));
  const auto b = noise_of(run_closed_loop(short_scenario(FilterKind::cbf, FeedbackKind::output)));
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) REQUIRE((a[k] - b[k]).norm() < 1e-9);
}

TEST_CASE("a run records every sample and the filter's status", "[closed_loop]") {
  const RunRecord r = run_closed_loop(short_scenario(FilterKind::cbf, FeedbackKind::state));
  REQUIRE(r.samples.size() == 201);  // t = 0, 0.2, ..., 40
  CHECK(r.samples.back().t == Approx(40.0));
  int active = 0;
  for (const SampleRecord& s : r.samples) {
    CHECK(s.filter_status != FilterStatus::off);
    active += s.filter_status == FilterStatus::active;
    // The applied input respects the box.
    CHECK(std::abs(s.u[0]) <= 0.3 + 1e-12);
    CHECK(std::abs(s.u[1]) <= std::numbers::pi / 4 + 1e-12);
    CHECK(std::abs(s.true_state[3]) <= 0.3 + 1e-12);
  }
  CHECK(active > 0);
  const RunRecord none = run_closed_loop(short_scenario(FilterKind::none, FeedbackKind::state));
  for (const SampleRecord& s : none.samples) CHECK(s.filter_status == FilterStatus::off);
}

TEST_CASE("an integrator failure during a run names the time and the state", "[closed_loop]") {
  Scenario sc = short_scenario(FilterKind::none, FeedbackKind::state);
  sc.integrator.max_steps = 1;
  sc.integrator.rtol = 1e-13;
  sc.integrator.atol = 1e-15;
  try {
    run_closed_loop(sc);
    FAIL("expected a RunError");
  } catch (const RunError& e) {
    const std::string what = e.what();
    CHECK(what.find("t = ") != std::string::npos);
    CHECK(what.find("psi=") != std::string::npos);
  }
}
