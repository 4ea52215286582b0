// The unicycle's fixture for the contracts stamped out over every vehicle (tests/support/vehicle_fixture.hpp).

#include "obs_track/vehicles/unicycle/unicycle_ekf.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"
#include "vehicle_fixture.hpp"

namespace obs_track::test {
namespace {

const VehicleFixtureRegistration registered{[] {
    const UnicycleParams p;
    VehicleFixture f;
    f.name = "unicycle";
    f.vehicle = std::make_shared<Unicycle>(p);
    f.estimator = std::make_shared<UnicycleEkf>(EkfParams{}, p.speed_max, Eigen::Vector4d::Zero());
    f.draw = [](RandomPoints& rng) {
      Sample s;
      s.x = Eigen::Vector4d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 3), rng.uniform(0.05, 0.25));
      s.target = {Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                  Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)), 0.0};
      s.u = Eigen::Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.7, 0.7));
      return s;
    };
    f.covariance = Eigen::Matrix4d::Identity() * 0.002;
    f.step = 1e-4;
    return f;
}};

}  // namespace
}  // namespace obs_track::test
