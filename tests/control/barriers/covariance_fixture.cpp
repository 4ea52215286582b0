// The covariance barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::BarrierFixture;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"covariance",
     [](const VehicleFixture& v, BarrierSoftness s) {
       return std::make_unique<CovarianceBarrier>(v.estimator->covariance_model(0.2), 0.02, 0.5, s);
     },
     [](const VehicleFixture& v, BarrierSoftness s) {
       return std::make_unique<CovarianceBarrier>(v.estimator->covariance_model(0.2), 0.001, 0.5, s);
     },
     0},
}};

}  // namespace
