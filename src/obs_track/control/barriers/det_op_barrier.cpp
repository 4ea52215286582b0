#include "obs_track/control/barriers/det_op_barrier.hpp"

#include "obs_track/control/glider_cbf_filter.hpp"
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

BarrierCondition GliderDetOpBarrier::condition(const Feedback& fb) const {
  const GliderBarrierConstraint k = glider_barrier_constraint(model_, fb, gamma_, margin_);
  BarrierCondition c;
  c.value = k.B - margin_;
  c.drift = k.c0;
  c.gain = Eigen::Vector3d(k.c_m, 0.0, k.c_d);
  c.curvature = Eigen::Matrix3d::Zero();
  c.curvature(2, 2) = 2.0 * k.c_dd;
  return c;
}

}  // namespace obs_track
