#include "obs_track/vehicles/backup_model.hpp"

namespace obs_track {

const char* to_string(BackupLaw law) {
  switch (law) {
    case BackupLaw::brake: return "brake";
    case BackupLaw::turn_away: return "turn_away";
    case BackupLaw::match: return "match";
  }
  return "?";
}

}  // namespace obs_track
