#pragma once
// A barrier's condition at a feedback, with the vehicle's relative motion there (what the
// filter hands every barrier, control/barrier.hpp).

#include "obs_track/control/barrier.hpp"

namespace obs_track::test {

inline BarrierCondition condition_at(const Barrier& barrier, const Vehicle& vehicle, const Feedback& feedback) {
  const RelativeMotion motion = vehicle.relative_motion(feedback);
  return barrier.condition(BarrierContext{feedback, motion, vehicle});
}

}  // namespace obs_track::test
