// The auv's fixture for the contracts stamped out over every vehicle (tests/support/vehicle_fixture.hpp).

#include "obs_track/vehicles/auv/auv.hpp"
#include "obs_track/vehicles/auv/auv_ekf.hpp"
#include "vehicle_fixture.hpp"

namespace obs_track::test {
namespace {

const VehicleFixtureRegistration registered{[] {
    const AuvParams p;
    VehicleFixture f;
    f.name = "auv";
    f.vehicle = std::make_shared<Auv>(p);
    f.estimator = std::make_shared<AuvEkf>(AuvEkfParams{}, p.speed_max, Eigen::Vector4d::Zero(), 1.0);
    f.draw = [](RandomPoints& rng) {
      Sample s;
      s.x.resize(5);
      s.x << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0.5, 4.0), rng.uniform(-3, 3), rng.uniform(0.05, 0.4);
      s.target = {Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                  Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)), rng.uniform(0.0, 3.0)};
      s.u = Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.7, 0.7), rng.uniform(-0.3, 0.3));
      return s;
    };
    f.covariance = Eigen::Matrix4d::Identity() * 0.002;
    f.step = 1e-4;
    return f;
}};

}  // namespace
}  // namespace obs_track::test
