#pragma once
// The backup laws a vehicle's backup model offers (vehicles/backup_model.hpp), as a scenario names
// them (filter.barriers.backup_set.law).

#include <array>

namespace obs_track {

// The backup law (filter.barriers.backup_set.law; docs/model/barriers.md, "backup_set").
enum class BackupLaw {
  brake,      // shed the speed at the deceleration limit and stay at rest (the glider: its brake, buoyancy reversed)
  turn_away,  // brake and turn away from the target at the turn limit (the glider: buoyancy away from the target's depth, tail at its limit)
  match,      // take up the target's velocity: relative rest (the glider: tail turning toward the target's course, buoyancy away from its depth)
};
inline constexpr std::array kBackupLaws{BackupLaw::brake, BackupLaw::turn_away, BackupLaw::match};
const char* to_string(BackupLaw);

}  // namespace obs_track
