// The inverse_condition barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::BarrierFixture;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"inverse_condition",
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<InverseConditionBarrier>(0.0, 0.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<InverseConditionBarrier>(0.5, 0.3, s); }, 1},
}};

}  // namespace
