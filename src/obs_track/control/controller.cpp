#include "obs_track/control/controller.hpp"

namespace obs_track {

const char* to_string(FilterStatus s) {
  switch (s) {
    case FilterStatus::off: return "off";
    case FilterStatus::inactive: return "inactive";
    case FilterStatus::active: return "active";
    case FilterStatus::infeasible: return "infeasible";
  }
  return "unknown";
}

}  // namespace obs_track
