// CVODE integration of the unicycle plant against the closed-form step, saturation included.

#include <catch2/catch.hpp>

#include "obs_track/sim/cvode_integrator.hpp"
#include "obs_track/vehicles/unicycle_kinematics.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

TEST_CASE("CVODE matches the exact unicycle step", "[integrator]") {
  for (IntegratorMethod method : {IntegratorMethod::adams, IntegratorMethod::bdf}) {
    const Vehicle& vehicle = test::fixture_vehicle("unicycle");
    auto plant = vehicle.make_plant();
    IntegratorParams params;
    params.method = method;
    CvodeIntegrator integrator(*plant, params);
    test::RandomPoints rng(9);
    double t = 0.0;
    int saturated = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::Vector4d s(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-3, 3), rng.uniform(-0.3, 0.3));
      const Eigen::Vector2d u(rng.uniform(-0.3, 0.3), rng.uniform(-0.785, 0.785));
      Eigen::VectorXd x = s;
      plant->hold(u);
      integrator.advance(t, t + 0.2, x);
      t += 0.2;
      const Eigen::Vector4d exact = unicycle_step<double>(s, u[0], u[1], 0.2, 0.3);
      if (std::abs(exact[3]) == 0.3) ++saturated;
      REQUIRE((x - exact).norm() < 1e-7);
      REQUIRE(std::abs(x[3]) <= 0.3);
    }
    CHECK(saturated > 10);  // the speed bound was exercised
  }
}

TEST_CASE("straight line at constant speed", "[integrator]") {
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  auto plant = vehicle.make_plant();
  CvodeIntegrator integrator(*plant, IntegratorParams{});
  Eigen::VectorXd x = Eigen::Vector4d(0, 0, 0.5, 0.2);
  plant->hold(Eigen::Vector2d(0, 0));
  for (int k = 0; k < 50; ++k) integrator.advance(k * 0.2, (k + 1) * 0.2, x);
  CHECK(x[0] == Approx(10.0 * 0.2 * std::cos(0.5)).epsilon(1e-9));
  CHECK(x[1] == Approx(10.0 * 0.2 * std::sin(0.5)).epsilon(1e-9));
}

TEST_CASE("integrator failure is a typed error with the time", "[integrator]") {
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  auto plant = vehicle.make_plant();
  IntegratorParams params;
  params.max_steps = 1;  // cannot reach the end of the sample
  params.rtol = 1e-12;
  params.atol = 1e-14;
  CvodeIntegrator integrator(*plant, params);
  Eigen::VectorXd x = Eigen::Vector4d(0, 0, 0, 0.2);
  plant->hold(Eigen::Vector2d(0.1, 0.7));
  try {
    integrator.advance(0.0, 0.2, x);
    FAIL("expected an IntegrationError");
  } catch (const IntegrationError& e) {
    CHECK(std::string(e.what()).find("CVode") != std::string::npos);
    CHECK(e.time() >= 0.0);
  }
}
