// The bearing_rate barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).
// Degree 0: its condition is asked a horizon ahead with the input held, not as a time
// derivative, so it is not compared with the plant's motion (tests/control/barriers/
// test_bearing_rate_barrier.cpp checks its look-ahead).

#include "obs_track/control/barriers/bearing_rate_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"bearing_rate",
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<BearingRateBarrier>(0.02, 1.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<BearingRateBarrier>(0.3, 1.0, s); }, 0},
}};

}  // namespace
