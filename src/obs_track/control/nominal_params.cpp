#include "obs_track/control/nominal_kind.hpp"
#include "obs_track/control/observability_mpc_params.hpp"
#include "obs_track/generated/nominal_params.hpp"

namespace obs_track {

NominalParams::NominalParams() {
  std::size_t i = 0;
#define OBS_TRACK_NOMINAL_DEFAULTS(name, Params, meaning) slots[i++] = Params{};
  OBS_TRACK_NOMINALS(OBS_TRACK_NOMINAL_DEFAULTS)
#undef OBS_TRACK_NOMINAL_DEFAULTS
}

// The spellings of the observability MPC's enum keys in scenario files.
const char* to_string(ObservabilityMetric metric) {
  switch (metric) {
    case ObservabilityMetric::barrier: return "barrier";
    case ObservabilityMetric::inverse_condition: return "inverse_condition";
  }
  return "?";
}

const char* to_string(ObservabilityMpcMethod method) {
  switch (method) {
    case ObservabilityMpcMethod::reference: return "reference";
    case ObservabilityMpcMethod::fast: return "fast";
  }
  return "?";
}

}  // namespace obs_track
