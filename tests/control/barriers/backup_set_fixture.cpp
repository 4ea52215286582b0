// The backup_set barrier's fixture for the barrier contract (tests/support/barrier_fixture.hpp).

#include "obs_track/control/barriers/backup_set_barrier.hpp"
#include "barrier_fixture.hpp"

using namespace obs_track;
using test::BarrierFixture;
using test::VehicleFixture;

namespace {

// The rollout's minimum differentiated by central differences of rollouts: each law once in each
// variant.
const test::BarrierFixtureRegistration registered{{
    {"backup_set",
     [](const VehicleFixture&, BarrierSoftness s) {
       return std::make_unique<BackupSetBarrier>(BackupSetSettings{0.3, 0.0, 0.0, 0.0, 3.0, 0.1, BackupLaw::brake}, s);
     },
     [](const VehicleFixture&, BarrierSoftness s) {
       return std::make_unique<BackupSetBarrier>(BackupSetSettings{2.0, 0.05, 0.0, 1.0, 3.0, 0.1, BackupLaw::turn_away}, s);
     },
     1},
    {"backup_set",
     [](const VehicleFixture&, BarrierSoftness s) {
       return std::make_unique<BackupSetBarrier>(BackupSetSettings{0.3, 0.0, 0.0, 0.0, 3.0, 0.1, BackupLaw::turn_away}, s);
     },
     [](const VehicleFixture&, BarrierSoftness s) {
       return std::make_unique<BackupSetBarrier>(BackupSetSettings{2.0, 0.05, 0.0, 1.0, 3.0, 0.1, BackupLaw::brake}, s);
     },
     1},
    {"backup_set",
     [](const VehicleFixture&, BarrierSoftness s) {
       return std::make_unique<BackupSetBarrier>(BackupSetSettings{0.3, 0.0, 0.0, 0.0, 3.0, 0.1, BackupLaw::match}, s);
     },
     [](const VehicleFixture&, BarrierSoftness s) {
       return std::make_unique<BackupSetBarrier>(BackupSetSettings{2.0, 0.05, 0.0, 1.0, 3.0, 0.1, BackupLaw::match}, s);
     },
     1},
}};

}  // namespace
