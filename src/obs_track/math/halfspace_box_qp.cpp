#include "obs_track/math/halfspace_box_qp.hpp"

#include <algorithm>
#include <cassert>
#include <array>
#include <span>

namespace obs_track {

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::inactive: return "inactive";
    case QpStatus::active: return "active";
    case QpStatus::infeasible: return "infeasible";
  }
  return "unknown";
}

namespace {

HalfspaceBoxVector clip(const HalfspaceBoxVector& u, const HalfspaceBoxQp& p) {
  return u.cwiseMax(p.lower).cwiseMin(p.upper);
}

HalfspaceBoxVector point_at(double lambda, const HalfspaceBoxQp& p) {
  return clip(p.nominal + lambda * p.a.cwiseQuotient(p.weights), p);
}

// The box corner (or face) that maximises a . u; free coordinates stay at the projection of
// the nominal so that the fallback changes no more than it must.
HalfspaceBoxVector box_maximiser(const HalfspaceBoxQp& p) {
  HalfspaceBoxVector u = clip(p.nominal, p);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (p.a[i] > 0.0) u[i] = p.upper[i];
    if (p.a[i] < 0.0) u[i] = p.lower[i];
  }
  return u;
}

}  // namespace

HalfspaceBoxQpSolution solve(const HalfspaceBoxQp& p) {
  assert(p.nominal.size() == p.a.size() && p.lower.size() == p.a.size());
  assert((p.lower.array() <= p.upper.array()).all() && (p.weights.array() > 0.0).all());

  HalfspaceBoxQpSolution out;
  out.u = clip(p.nominal, p);
  out.residual = p.a.dot(out.u) - p.b;
  if (out.residual >= 0.0) return out;

  const HalfspaceBoxVector best = box_maximiser(p);
  if (p.a.dot(best) < p.b) {
    out.u = best;
    out.status = QpStatus::infeasible;
    out.residual = p.a.dot(best) - p.b;
    return out;
  }

  // Breakpoints of the piecewise-linear g(lambda) = a . u(lambda): where a coordinate enters or
  // leaves its bounds. Between breakpoints g is linear, so the root is found exactly.
  // (At most two per input and 0: fixed storage.)
  std::array<double, 2 * HalfspaceBoxVector::MaxRowsAtCompileTime + 1> breaks_store{};
  std::size_t count = 0;
  breaks_store[count++] = 0.0;
  for (Eigen::Index i = 0; i < p.a.size(); ++i) {
    if (p.a[i] == 0.0) continue;
    const double slope = p.a[i] / p.weights[i];
    for (double bound : {p.lower[i], p.upper[i]}) {
      const double lambda = (bound - p.nominal[i]) / slope;
      if (lambda > 0.0) breaks_store[count++] = lambda;
    }
  }
  std::sort(breaks_store.begin(), breaks_store.begin() + static_cast<std::ptrdiff_t>(count));
  const std::span<const double> breaks(breaks_store.data(), count);

  double lambda_lo = 0.0;
  double g_lo = p.a.dot(point_at(0.0, p));
  for (std::size_t k = 1; k <= breaks.size(); ++k) {
    // Past the last breakpoint g is constant at its maximum, which reaches b (checked above).
    const double lambda_hi = k < breaks.size() ? breaks[k] : lambda_lo + 1.0;
    const double g_hi = p.a.dot(point_at(lambda_hi, p));
    if (g_hi >= p.b) {
      const double lambda =
          g_hi > g_lo ? lambda_lo + (p.b - g_lo) * (lambda_hi - lambda_lo) / (g_hi - g_lo) : lambda_hi;
      out.u = point_at(lambda, p);
      out.status = QpStatus::active;
      out.multiplier = lambda;
      out.residual = p.a.dot(out.u) - p.b;
      return out;
    }
    lambda_lo = lambda_hi;
    g_lo = g_hi;
  }
  // Unreachable in exact arithmetic; in floating point return the box maximiser.
  out.u = best;
  out.status = QpStatus::active;
  out.residual = p.a.dot(best) - p.b;
  return out;
}

}  // namespace obs_track
