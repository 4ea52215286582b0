// The min_range barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::BarrierFixture;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"min_range", [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<MinRangeBarrier>(0.3, 0.0, 0.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<MinRangeBarrier>(2.0, 0.05, 1.0, s); }, 2},
}};

}  // namespace
