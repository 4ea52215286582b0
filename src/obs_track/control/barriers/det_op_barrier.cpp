#include "obs_track/control/barriers/det_op_barrier.hpp"

#include "obs_track/vehicles/unicycle.hpp"

namespace obs_track {

BarrierCondition UnicycleDetOpBarrier::condition(const Feedback& fb) const {
  const BarrierTerms t = unicycle_barrier(fb.state.head<4>(), fb.target);
  BarrierCondition c;
  c.value = t.B - margin_;
  // With margin 0 this is bit for bit the single-barrier filter's -b = LfB + gamma B.
  c.drift = t.LfB + gamma_ * c.value;
  c.gain = t.LgB;
  return c;
}

}  // namespace obs_track
