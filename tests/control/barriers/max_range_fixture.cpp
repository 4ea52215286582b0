// The max_range barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/max_range_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"max_range", [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<MaxRangeBarrier>(5.0, 0.0, 0.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<MaxRangeBarrier>(1.0, 0.05, 1.0, s); }, 2},
}};

}  // namespace
