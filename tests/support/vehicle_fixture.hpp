#pragma once
// A vehicle's fixture for the contracts stamped out over every vehicle (the barrier contract,
// tests/control/barriers/test_barrier_contract.cpp): the vehicle, its estimator and a draw of
// random states, targets and inputs. Each vehicle registers its own beside its tests
// (tests/vehicles/<name>/), so that adding a vehicle touches no shared test file:
//   const test::VehicleFixtureRegistration registered{[] { VehicleFixture f; ...; return f; }};
// The contract's first test case fails until every registered vehicle (kVehicleKinds) has one.

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "obs_track/control/cbf_solver_params.hpp"
#include "obs_track/estimation/estimator.hpp"
#include "obs_track/targets/target_path.hpp"
#include "obs_track/vehicles/vehicle.hpp"
#include "test_support.hpp"

namespace obs_track::test {

// A random sample of a vehicle: its true plant state, the target, an input in the box.
struct Sample {
  Eigen::VectorXd x;
  TargetState target;
  Eigen::VectorXd u;
};

struct VehicleFixture {
  std::string name;
  std::shared_ptr<const Vehicle> vehicle;
  std::shared_ptr<const Estimator> estimator;   // supplies the covariance model
  std::function<Sample(RandomPoints&)> draw;
  Eigen::MatrixXd covariance;                    // the estimator's covariance at the samples
  double step;                                   // s, the second difference's step (a tenth for the first)
  // The filter's input weighting in the vehicle's scenarios (default_scenario's).
  InputWeighting weighting = InputWeighting::unit;
};

// The fixtures registered so far (all of them once main has started: registration runs during
// static initialisation of the test program).
inline std::vector<VehicleFixture>& registered_vehicle_fixtures() {
  static std::vector<VehicleFixture> fixtures;
  return fixtures;
}

// The registered fixture's vehicle by name, at its part's default parameters: the reference
// vehicle of the tests of shared code (the integrator, the loop, the filter, the barriers),
// reached through the Vehicle interface so that those tests do not recompile when the vehicle's
// class changes.
inline const VehicleFixture& registered_vehicle_fixture(const std::string& name) {
  for (const VehicleFixture& f : registered_vehicle_fixtures())
    if (f.name == name) return f;
  throw std::logic_error("no vehicle fixture registered as '" + name + "'");
}
inline const Vehicle& fixture_vehicle(const std::string& name) { return *registered_vehicle_fixture(name).vehicle; }

struct VehicleFixtureRegistration {
  explicit VehicleFixtureRegistration(const std::function<VehicleFixture()>& make) {
    registered_vehicle_fixtures().push_back(make());
  }
};

}  // namespace obs_track::test
