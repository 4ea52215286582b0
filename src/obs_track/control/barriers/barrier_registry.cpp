#include "obs_track/control/barriers/barrier_registry.hpp"

namespace obs_track {

BarrierParams::BarrierParams() {
#define OBS_TRACK_BARRIER_SLOT(name, Part) slots[index_of(BarrierKind::name)] = Part::Params{};
  OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_SLOT)
#undef OBS_TRACK_BARRIER_SLOT
}

}  // namespace obs_track
