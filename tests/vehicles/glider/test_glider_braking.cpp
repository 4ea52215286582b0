// The glider's braking deceleration (vehicles/glider/glider_braking.hpp), measured on the model: every
// braking run stops, a_b is the worst glide's best run, and holding the glide's own input does
// not stop it (the measurement is of the brake, not of the horizon).

#include <catch2/catch.hpp>
#include <algorithm>
#include <limits>

#include "obs_track/vehicles/glider/glider_braking.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

TEST_CASE("glider braking deceleration: the worst glide's best brake, every run stopped", "[glider][braking]") {
  const GliderParams p;
  const std::vector<GliderBrakingRun> runs = glider_braking_runs(p);
  REQUIRE(runs.size() == 12);
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < runs.size(); i += 2) {
    INFO("glide m0 " << runs[i].glide.m0);
    CHECK(runs[i].stopped);
    CHECK(runs[i + 1].stopped);
    CHECK(runs[i].speed > 0.1);
    // The tail at its limit turns the glider off its line: it stops sooner than buoyancy alone.
    CHECK(runs[i + 1].distance < runs[i].distance);
    worst = std::min(worst, std::max(runs[i].deceleration(), runs[i + 1].deceleration()));
  }
  const double a = glider_braking_deceleration(p);
  CHECK(a == worst);
  CHECK(a > 0.05);
  CHECK(a < 1.0);
  // The vehicle at the same (default) parameters, its registered fixture's.
  const Vehicle& glider = test::fixture_vehicle("glider");
  CHECK(glider.braking_deceleration(Feedback{}).value() == a);
  // Holding the glide's own input is no brake: the glider does not stop in 20 s.
  const GliderInput glide{0.03, 0.005, 0.0};
  CHECK_FALSE(simulate_glider_braking(p, glide, glide, 20.0).stopped);
}
