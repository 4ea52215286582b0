#include "obs_track/control/unicycle_cbf_filter.hpp"

#include <cmath>

#include "obs_track/vehicles/unicycle.hpp"

namespace obs_track {

FilterResult UnicycleCbfFilter::filter(const Feedback& fb, const InputBox& box,
                                       const Eigen::VectorXd& u_nominal) {
  const BarrierTerms t = unicycle_barrier(fb.state.head<4>(), fb.target);
  HalfspaceBoxQp qp;
  qp.nominal = u_nominal;
  qp.weights = Eigen::Vector2d::Ones();
  qp.a = t.LgB;
  qp.b = -t.LfB - gamma_ * t.B;
  qp.lower = box.lower;
  qp.upper = box.upper;
  const HalfspaceBoxQpSolution s = solve(qp);

  FilterResult r;
  r.u = s.u;
  r.barrier = t.B;
  r.residual = s.residual;
  r.residual_scale = std::abs(t.LfB) + gamma_ * t.B + std::abs(t.LgB.dot(s.u));
  switch (s.status) {
    case QpStatus::inactive: r.status = FilterStatus::inactive; break;
    case QpStatus::active: r.status = FilterStatus::active; break;
    case QpStatus::infeasible: r.status = FilterStatus::infeasible; break;
  }
  return r;
}

}  // namespace obs_track
