#include "obs_track/control/glider_cbf_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <Eigen/Geometry>
#include <nlopt.hpp>

#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/math/halfspace_box_qp.hpp"
#include "obs_track/vehicles/glider.hpp"
#include "obs_track/vehicles/glider_model.hpp"

namespace obs_track {

namespace {

using Index = GliderFeedbackIndex;

// D' at body acceleration v_dot (everything else fixed).
struct DeterminantRate {
  Eigen::Matrix3d R;
  Eigen::Vector3d v, w;
  Eigen::Vector2d rel, target_acc;
  double operator()(const Eigen::Vector3d& v_dot) const {
    const Eigen::Vector2d a = (R * (w.cross(v) + v_dot)).head<2>() - target_acc;
    return rel.x() * a.y() - rel.y() * a.x();
  }
};

// The 2-D problem in (m0, delta); r_p1 does not enter the constraint and stays at its nominal.
struct SlsqpProblem {
  const GliderBarrierConstraint* c;
  double m0_nom, delta_nom, m0_scale, delta_scale;
};

double objective(unsigned, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const SlsqpProblem*>(data);
  const double a = (x[0] - p->m0_nom) / p->m0_scale, b = (x[1] - p->delta_nom) / p->delta_scale;
  if (grad) {
    grad[0] = 2.0 * a / p->m0_scale;
    grad[1] = 2.0 * b / p->delta_scale;
  }
  return a * a + b * b;
}

// NLopt's convention is fc(x) <= 0: -c(u) <= 0. Scaled by the constraint's size so the solver's
// tolerance is relative.
double constraint(unsigned, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const SlsqpProblem*>(data);
  const GliderBarrierConstraint& c = *p->c;
  if (grad) {
    grad[0] = -c.c_m;
    grad[1] = -(c.c_d + 2.0 * c.c_dd * x[1]);
  }
  return -c.value(x[0], x[1]);
}

// max over the interval of c_d d + c_dd d^2 (endpoints and the vertex).
double best_delta(const GliderBarrierConstraint& c, double lo, double hi) {
  double best = lo;
  auto f = [&](double d) { return c.c_d * d + c.c_dd * d * d; };
  if (f(hi) > f(best)) best = hi;
  if (c.c_dd < 0.0) {
    const double vertex = std::clamp(-c.c_d / (2.0 * c.c_dd), lo, hi);
    if (f(vertex) > f(best)) best = vertex;
  }
  return best;
}

}  // namespace

GliderBarrierConstraint glider_barrier_constraint(const GliderParams& model, const Feedback& fb, double gamma,
                                                  double margin) {
  const Eigen::VectorXd& s = fb.state;
  DeterminantRate rate;
  rate.R = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
  rate.v = s.segment<3>(Index::v1);
  rate.w = s.segment<3>(Index::w1);
  rate.rel = Eigen::Vector2d(s[Index::x_r], s[Index::y_r]);
  rate.target_acc = fb.target.acceleration;

  const Eigen::Vector2d vel = (rate.R * rate.v).head<2>() - fb.target.velocity;
  GliderBarrierConstraint c;
  c.D = rate.rel.x() * vel.y() - rate.rel.y() * vel.x();
  c.B = c.D * c.D;

  // v' = a + m0 g r3 / m + b delta + q delta^2 exactly, so D' has the same form.
  auto d_rate = [&](double m0, double delta) {
    return rate(glider_accelerations(model, rate.R, rate.v, rate.w, GliderInput{m0, 0.0, delta}).v_dot);
  };
  const double at0 = d_rate(0.0, 0.0), plus = d_rate(0.0, 1.0), minus = d_rate(0.0, -1.0);
  const double m_slope = d_rate(1.0, 0.0) - at0;
  c.c0 = 2.0 * c.D * at0 + gamma * (c.B - margin);
  c.c_m = 2.0 * c.D * m_slope;
  c.c_d = 2.0 * c.D * 0.5 * (plus - minus);
  c.c_dd = 2.0 * c.D * (0.5 * (plus + minus) - at0);
  return c;
}

GliderCbfFilter::GliderCbfFilter(const GliderParams& model, const CbfParams& params)
    : barrier_(std::make_unique<GliderDetOpBarrier>(model, params.gamma, params.barriers.det_op.margin,
                                                    BarrierSoftness{false, params.barriers.det_op.penalty})) {}

FilterResult GliderCbfFilter::filter(const Feedback& fb, const InputBox& box, const Eigen::VectorXd& u_nominal) {
  // The barrier's condition as c0 + c_m m0 + c_d delta + c_dd delta^2.
  const BarrierCondition k = barrier_->condition(fb);
  assert(k.gain.size() == 3 && k.gain[1] == 0.0);
  GliderBarrierConstraint c;
  c.c0 = k.drift;
  c.c_m = k.gain[0];
  c.c_d = k.gain[2];
  c.c_dd = k.affine() ? 0.0 : 0.5 * k.curvature(2, 2);
  FilterResult r = enforce(c, box, u_nominal);
  r.barrier = k.value;
  r.barriers = {{k.value, r.residual, 0.0, r.status == FilterStatus::active}};
  return r;
}

FilterResult GliderCbfFilter::enforce(const GliderBarrierConstraint& c, const InputBox& box,
                                      const Eigen::VectorXd& u_nominal) {
  FilterResult r;
  r.u = u_nominal.cwiseMax(box.lower).cwiseMin(box.upper);
  const double m_lo = box.lower[0], m_hi = box.upper[0], d_lo = box.lower[2], d_hi = box.upper[2];
  const double m_scale = std::max(std::abs(m_lo), std::abs(m_hi));
  const double d_scale = std::max(std::abs(d_lo), std::abs(d_hi));
  const double c_scale = std::max({std::abs(c.c0), std::abs(c.c_m) * m_scale, std::abs(c.c_d) * d_scale, 1e-300});
  r.residual_scale = c_scale;

  if (c.value(r.u[0], r.u[2]) >= 0.0) {
    r.status = FilterStatus::inactive;
    r.residual = c.value(r.u[0], r.u[2]);
    return r;
  }
  // Infeasible: no box point satisfies c >= 0. Apply the maximiser of c.
  const double m_best = c.c_m > 0 ? m_hi : (c.c_m < 0 ? m_lo : r.u[0]);
  const double d_best = best_delta(c, d_lo, d_hi);
  if (c.value(m_best, d_best) < 0.0) {
    r.u[0] = m_best;
    r.u[2] = d_best;
    r.status = FilterStatus::infeasible;
    r.residual = c.value(m_best, d_best);
    return r;
  }

  // Start: the exact solution with c linearised in delta about the nominal.
  HalfspaceBoxQp qp;
  qp.nominal = Eigen::Vector2d(r.u[0], r.u[2]);
  qp.weights = Eigen::Vector2d(1.0 / (m_scale * m_scale), 1.0 / (d_scale * d_scale));
  const double slope_d = c.c_d + 2.0 * c.c_dd * r.u[2];
  qp.a = Eigen::Vector2d(c.c_m, slope_d);
  qp.b = -(c.value(r.u[0], r.u[2]) - c.c_m * r.u[0] - slope_d * r.u[2]);
  qp.lower = Eigen::Vector2d(m_lo, d_lo);
  qp.upper = Eigen::Vector2d(m_hi, d_hi);
  const HalfspaceBoxQpSolution start = solve(qp);

  SlsqpProblem problem{&c, r.u[0], r.u[2], m_scale, d_scale};
  nlopt::opt opt(nlopt::LD_SLSQP, 2);
  opt.set_lower_bounds({m_lo, d_lo});
  opt.set_upper_bounds({m_hi, d_hi});
  opt.set_min_objective(objective, &problem);
  opt.add_inequality_constraint(constraint, &problem, 1e-10 * c_scale);
  opt.set_xtol_rel(1e-10);
  opt.set_maxeval(200);
  std::vector<double> x{start.u[0], start.u[1]};
  double best_cost = 0.0;
  bool solved = false;
  try {
    opt.optimize(x, best_cost);
    solved = true;
  } catch (const std::exception&) {
    solved = false;  // roundoff-limited or failed: fall back below
  }
  // Accept SLSQP's answer only when it satisfies the constraint; otherwise use a feasible
  // point: the linearised solution if it is feasible, else the maximiser of c.
  if (!solved || c.value(x[0], x[1]) < -1e-9 * c_scale) {
    if (c.value(start.u[0], start.u[1]) >= 0.0) {
      x = {start.u[0], start.u[1]};
    } else {
      x = {m_best, d_best};
    }
  }
  r.u[0] = x[0];
  r.u[2] = x[1];
  r.status = FilterStatus::active;
  r.residual = c.value(x[0], x[1]);
  return r;
}

}  // namespace obs_track
