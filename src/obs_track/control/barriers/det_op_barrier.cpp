#include "obs_track/control/barriers/det_op_barrier.hpp"

#include <Eigen/Geometry>

#include "obs_track/control/glider_cbf_filter.hpp"
#include "obs_track/vehicles/glider.hpp"
#include "obs_track/vehicles/glider_model.hpp"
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
  if (input_ == DetOpInput::turn_rate) {
    using Index = GliderFeedbackIndex;
    const Eigen::VectorXd& s = fb.state;
    const Eigen::Matrix3d R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
    const Eigen::Vector2d vh = (R * s.segment<3>(Index::v1)).head<2>();
    const Eigen::Vector2d rel(s[Index::x_r], s[Index::y_r]), vel = vh - fb.target.velocity;
    const Eigen::Vector2d a_ta = fb.target.acceleration;
    const double D = rel.x() * vel.y() - rel.y() * vel.x();
    const double speed_h = vh.norm();
    // p_r . t V_h = p_r . v_h, so D' = G V_h (p_r . v_h) delta - p_r x a_ta.
    const double per_delta = turn_gain_ * speed_h * rel.dot(vh);
    BarrierCondition c;
    c.value = D * D - margin_;
    c.drift = 2.0 * D * -(rel.x() * a_ta.y() - rel.y() * a_ta.x()) + gamma_ * c.value;
    c.gain = Eigen::Vector3d(0.0, 0.0, 2.0 * D * per_delta);
    c.curvature = Eigen::Matrix3d::Zero();
    return c;
  }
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
