// The stopping_distance barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/stopping_distance_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::BarrierFixture;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"stopping_distance",
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<StoppingDistanceBarrier>(0.3, 0.0, 0.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<StoppingDistanceBarrier>(2.0, 0.05, 1.0, s); },
     1},
}};

}  // namespace
