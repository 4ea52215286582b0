#include "obs_track/estimation/estimator_kind.hpp"
#include "obs_track/generated/estimator_params.hpp"

namespace obs_track {

EstimatorParams::EstimatorParams() {
  std::size_t i = 0;
#define OBS_TRACK_ESTIMATOR_DEFAULTS(name, Params, unknown, meaning) slots[i++] = Params{};
  OBS_TRACK_ESTIMATORS(OBS_TRACK_ESTIMATOR_DEFAULTS)
#undef OBS_TRACK_ESTIMATOR_DEFAULTS
}

}  // namespace obs_track
