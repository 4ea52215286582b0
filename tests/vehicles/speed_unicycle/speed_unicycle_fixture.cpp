// The speed unicycle's fixture for the contracts stamped out over every vehicle (tests/support/vehicle_fixture.hpp).

#include "obs_track/vehicles/speed_unicycle/speed_unicycle.hpp"
#include "obs_track/vehicles/speed_unicycle/speed_unicycle_ekf.hpp"
#include "vehicle_fixture.hpp"

namespace obs_track::test {
namespace {

const VehicleFixtureRegistration registered{[] {
    const SpeedUnicycleParams p;
    VehicleFixture f;
    f.name = "speed_unicycle";
    f.vehicle = std::make_shared<SpeedUnicycle>(p);
    f.estimator = std::make_shared<SpeedUnicycleEkf>(SpeedUnicycleEkfParams{}, Eigen::Vector3d::Zero());
    f.draw = [p](RandomPoints& rng) {
      Sample s;
      s.x = Eigen::Vector4d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 3), rng.uniform(0.0, p.speed_max));
      s.target = {Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                  Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)), 0.0};
      s.u = Eigen::Vector2d(rng.uniform(p.speed_min, p.speed_max), rng.uniform(-p.turn_rate_max, p.turn_rate_max));
      return s;
    };
    f.covariance = Eigen::Matrix3d::Identity() * 0.002;
    f.step = 1e-4;
    return f;
}};

}  // namespace
}  // namespace obs_track::test
