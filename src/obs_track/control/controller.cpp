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

const char* to_string(SolverStatus s) {
  switch (s) {
    case SolverStatus::none: return "none";
    case SolverStatus::converged: return "converged";
    case SolverStatus::max_evaluations: return "max_evaluations";
    case SolverStatus::roundoff: return "roundoff";
    case SolverStatus::failed: return "failed";
  }
  return "unknown";
}

}  // namespace obs_track
