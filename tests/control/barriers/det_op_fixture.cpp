// The det_op barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::BarrierFixture;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"det_op", [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<DetOpBarrier>(0.0, 0.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<DetOpBarrier>(0.5, 0.05, s); }, 1},
}};

}  // namespace
