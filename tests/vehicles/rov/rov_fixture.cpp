// The rov's fixture for the contracts stamped out over every vehicle (tests/support/vehicle_fixture.hpp).

#include "obs_track/vehicles/rov/rov.hpp"
#include "obs_track/vehicles/rov/rov_ekf.hpp"
#include "vehicle_fixture.hpp"

namespace obs_track::test {
namespace {

const VehicleFixtureRegistration registered{[] {
    const RovParams p;
    VehicleFixture f;
    f.name = "rov";
    f.vehicle = std::make_shared<Rov>(p);
    f.estimator = std::make_shared<RovEkf>(RovEkfParams{}, p, Eigen::Vector4d::Zero(), 0.0, 1.0);
    f.draw = [p](RandomPoints& rng) {
      Sample s;
      s.x.resize(8);
      s.x << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0.5, 4.0), rng.uniform(-3, 3),
          rng.uniform(-p.surge_max, p.surge_max), rng.uniform(-p.sway_max, p.sway_max),
          rng.uniform(-p.heave_max, p.heave_max), rng.uniform(-p.yaw_rate_max, p.yaw_rate_max);
      s.target = {Eigen::Vector2d::Zero(), Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
                  Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)), rng.uniform(0.0, 3.0)};
      s.u = Eigen::Vector4d(rng.uniform(-p.surge_max, p.surge_max), rng.uniform(-p.sway_max, p.sway_max),
                            rng.uniform(-p.heave_max, p.heave_max), rng.uniform(-p.yaw_rate_max, p.yaw_rate_max));
      return s;
    };
    f.covariance = Eigen::Matrix4d::Identity() * 0.002;
    f.step = 1e-4;
    return f;
}};

}  // namespace
}  // namespace obs_track::test
