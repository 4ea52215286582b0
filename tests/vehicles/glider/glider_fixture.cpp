// The glider's fixture for the contracts stamped out over every vehicle (tests/support/vehicle_fixture.hpp).

#include "obs_track/vehicles/glider/glider_ekf.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "vehicle_fixture.hpp"
#include "glider_test_support.hpp"

namespace obs_track::test {
namespace {

const VehicleFixtureRegistration registered{[] {
    const GliderParams p;
    VehicleFixture f;
    f.name = "glider";
    f.vehicle = std::make_shared<Glider>(p);
    f.estimator = std::make_shared<GliderEkf>(GliderEkfParams{}, Eigen::Vector2d::Zero(), 0.0);
    f.draw = [](RandomPoints& rng) {
      RandomGliderCase c = random_glider_case(rng);
      c.target.depth = rng.uniform(0.0, 4.0);
      Sample s;
      s.x.resize(kGliderStateSize);
      pack_glider_state(c.state, s.x.data());
      s.target = c.target;
      s.u = Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.02, 0.02), rng.uniform(-0.7, 0.7));
      return s;
    };
    f.covariance = Eigen::Matrix2d::Identity() * 0.01;
    f.step = 1e-3;
    f.weighting = InputWeighting::box;
    return f;
}};

}  // namespace
}  // namespace obs_track::test
