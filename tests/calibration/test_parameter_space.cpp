#include <catch2/catch.hpp>

#include "obs_track/calibration/parameter_space.hpp"

using namespace obs_track::calibration;

TEST_CASE("the parameter space maps [0, 1] onto the bounds, on a log scale where asked", "[calibration]") {
  Parameter lin{"g", "filter.gamma", Scale::linear, 0.0, 2.0, 0.5, {}};
  Parameter lg{"q", "ekf.process_std", Scale::log, 0.1, 10.0, 1.0, {0.003, 0.003, 0.01, 0.005}};
  CHECK(bounds_problem(lin).empty());
  CHECK(bounds_problem(lg).empty());
  const ParameterSpace space({lin, lg});
  CHECK(space.from_unit(0, 0.0) == 0.0);
  CHECK(space.from_unit(0, 1.0) == 2.0);
  CHECK(space.from_unit(0, 0.75) == 1.5);
  CHECK(space.from_unit(1, 0.5) == Approx(1.0));
  CHECK(space.from_unit(1, 0.25) == Approx(std::sqrt(0.1)));
  CHECK(space.from_unit(1, 2.0) == 10.0);  // clamped
  // The start comes back to the bit from its own coordinate.
  const std::vector<double> u = space.unit_start();
  CHECK(space.from_unit(0, u[0]) == 0.5);
  CHECK(space.from_unit(1, u[1]) == 1.0);
  CHECK(space.override_text(0, 0.5) == "filter.gamma=0.5");
  CHECK(space.override_text(1, 2.0) == "ekf.process_std=[0.006, 0.006, 0.02, 0.01]");
}

TEST_CASE("bad bounds are named", "[calibration]") {
  CHECK(bounds_problem({"a", "k", Scale::linear, 1.0, 1.0, 1.0, {}}).find("min < max") != std::string::npos);
  CHECK(bounds_problem({"a", "k", Scale::log, 0.0, 1.0, 0.5, {}}).find("min > 0 on a log scale") != std::string::npos);
  CHECK(bounds_problem({"a", "k", Scale::linear, 0.0, 1.0, 2.0, {}}).find("start within") != std::string::npos);
}
