// The bearing-rate barrier (control/barriers/bearing_rate_barrier.hpp): its value is the
// line-of-sight rate's barrier a horizon ahead, its linearisation matches the exact look-ahead
// to first order, and in the closed loop it keeps a station-keeping tracker's line of sight
// turning.

#include <catch2/catch.hpp>

#include <cmath>

#include "obs_track/control/barriers/bearing_rate_barrier.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/batch.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("bearing_rate: h ahead is sigma (p x v) - rate |p|^2 of the held input's expansion", "[barriers][bearing_rate]") {
  const SpeedUnicycle vehicle{SpeedUnicycleParams{}};
  Feedback fb;
  fb.state = Eigen::Vector3d(0.0, -30.0, 0.0);  // south of the target, heading east
  fb.target = {Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d::Zero(), 0.0};
  const RelativeMotion m = vehicle.relative_motion(fb);
  const BearingRateBarrier b(0.02, 2.0, BarrierSoftness{});
  const Eigen::VectorXd u = Eigen::Vector2d(1.5, 0.1);
  const BarrierContext ctx{fb, m, vehicle, nullptr, &u};
  // By hand: v = (1.5, -0.3), a = u r (-sin 0, cos 0) = (0, 0.15); T = 2.
  const Eigen::Vector2d v(1.5, -0.3), a(0.0, 0.15);
  const Eigen::Vector2d p1 = Eigen::Vector2d(0.0, -30.0) + 2.0 * v + 2.0 * a;
  const Eigen::Vector2d v1 = v + 2.0 * a;
  const double h = (p1.x() * v1.y() - p1.y() * v1.x()) - 0.02 * p1.squaredNorm();
  const BarrierCondition c = b.condition(ctx);
  CHECK(c.value == Approx(h).epsilon(1e-12));
  CHECK(b.exact(ctx, u).residual == Approx(h).epsilon(1e-12));
  // Linearised about u: exact at u, first-order nearby.
  CHECK(c.at(u) == Approx(h).epsilon(1e-9));
  const Eigen::VectorXd near = u + Eigen::Vector2d(1e-4, -1e-4);
  CHECK(c.at(near) == Approx(b.exact(ctx, near).residual).epsilon(1e-6));
  // Faster eastward makes the line of sight turn faster (counterclockwise seen from the target).
  CHECK(c.gain[0] > 0.0);
}

// Measured when written (seeds 1-20): without the barrier 19 of 20 station-keeping runs diverge
// (final E_loc above 5 m), with it 5 of 20.
TEST_CASE("bearing_rate keeps a station-keeping tracker's estimate of the target from diverging", "[barriers][bearing_rate][closed_loop]") {
  std::vector<Scenario> runs;
  for (const char* name : {"station_keeping", "station_keeping_bearing_rate"})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      runs.push_back(io::load_scenario(test::source_path(std::string("scenarios/localization/") + name + ".yaml")));
      runs.back().noise.seed = seed;
    }
  int diverged[2] = {0, 0};
  const std::vector<BatchOutcome> out = run_batch(runs, 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    REQUIRE(out[i].metrics.has_value());
    diverged[i / 10] += out[i].metrics->target_err_final_m > 5.0 ? 1 : 0;
  }
  INFO("diverged without the barrier " << diverged[0] << " of 10, with it " << diverged[1]);
  CHECK(diverged[0] >= 8);
  CHECK(diverged[1] <= 5);
}
