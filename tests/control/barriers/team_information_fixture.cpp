// The team_information barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).
// Degree 0: its condition is asked a horizon ahead with the input held, not as a time derivative.
// The contract's feedback has no team: the barrier has nothing to keep there (h = 0, always
// met); tests/control/barriers/test_team_barriers.cpp checks it with a team.

#include "obs_track/control/barriers/team_information_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::VehicleFixture;

namespace {

const test::BarrierFixtureRegistration registered{{
    {"team_information",
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<TeamInformationBarrier>(0.5, 1.0, s); },
     [](const VehicleFixture&, BarrierSoftness s) { return std::make_unique<TeamInformationBarrier>(0.9, 2.0, s); }, 0},
}};

}  // namespace
