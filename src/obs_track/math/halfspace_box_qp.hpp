#pragma once
// The exact small QP behind the CBF filter (paper Eq. 17):
//
//   minimise  sum_i w_i (u_i - u_nom_i)^2
//   subject to  a . u >= b   and   lo <= u <= hi.
//
// One linear constraint and a box: the KKT conditions give u(lambda) =
// clip(u_nom + lambda a / w, lo, hi) with lambda >= 0, and a . u(lambda) is piecewise linear
// and non-decreasing in lambda, so the active case is solved exactly by walking the
// breakpoints. No iterations, no tolerances.

#include <Eigen/Core>

namespace obs_track {

// Vectors with their storage inside (at most 8 inputs): building and solving the problem
// allocates nothing, as the one-barrier filter does it at every control step. The
// arithmetic is that of dynamic vectors (the same element-wise operations and dot products).
using HalfspaceBoxVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

enum class QpStatus {
  inactive,    // the box projection of u_nom already satisfies a . u >= b
  active,      // the constraint binds: a . u = b at the optimum
  infeasible,  // no box point satisfies it; u maximises a . u over the box
};

const char* to_string(QpStatus);

struct HalfspaceBoxQp {
  HalfspaceBoxVector nominal;  // u_nom
  HalfspaceBoxVector weights;  // w_i > 0
  HalfspaceBoxVector a;
  double b = 0.0;
  HalfspaceBoxVector lower;  // lo <= hi, componentwise
  HalfspaceBoxVector upper;
};

struct HalfspaceBoxQpSolution {
  HalfspaceBoxVector u;
  QpStatus status = QpStatus::inactive;
  double multiplier = 0.0;  // lambda of the linear constraint
  double residual = 0.0;    // a . u - b (negative only when infeasible)
};

HalfspaceBoxQpSolution solve(const HalfspaceBoxQp& problem);

}  // namespace obs_track
