// The separation barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).
// Degree 0: its condition is asked a horizon ahead with the input held, not as a time derivative.
// The contract's feedback has no team: the barrier has nothing to keep there (h = 0, always
// met); tests/control/barriers/test_team_barriers.cpp checks it with a team.

#include "obs_track/control/barriers/separation_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"separation",
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<SeparationBarrier>(10.0, 1.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<SeparationBarrier>(30.0, 2.0, s); }, 0},
}};

}  // namespace
