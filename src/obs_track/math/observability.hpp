#pragma once
// Observability measures of a (possibly rectangular) observability matrix.

#include <Eigen/Core>

namespace obs_track {

// sigma_min / sigma_max in [0, 1] (the paper's C^{-1}); 0 for the zero matrix. Instantiated
// for dynamic sizes and for the unicycle's 6x4 matrix of Eq. 19: a fixed-size SVD allocates
// nothing, and for this matrix gives the dynamic one's values to the bit (tested), so the
// per-sample score costs less without changing a digit.
template <int Rows, int Cols>
double inverse_condition_number(const Eigen::Matrix<double, Rows, Cols>& observability_matrix);

// The same for a 2x2 matrix in closed form (the per-step O_p of Eq. 15 and Eq. 22).
double inverse_condition_number_2x2(double a, double b, double c, double d);

// lambda_max of a symmetric 2x2 matrix (closed form), and lambda_min / lambda_max (0 for the
// zero matrix): for covariances and Gramians, whose singular values are their eigenvalues.
double largest_eigenvalue_2x2(const Eigen::Matrix2d& m);
double inverse_condition_symmetric_2x2(const Eigen::Matrix2d& m);

// The same formula for any scalar type (AutoDiff in the MPC's cost), with the square root kept
// differentiable where sigma_min = sigma_max: its argument (sigma_max^2 - sigma_min^2)^2 gets
// 1e-12 ||M||_F^4 added, which moves the value by at most about 1e-6 there and by far less
// elsewhere. Not differentiable at det = 0, where sigma_min / sigma_max has a kink (|det|).
template <class S>
S inverse_condition_number_2x2_smooth(const S& a, const S& b, const S& c, const S& d) {
  using std::abs;
  using std::sqrt;
  const S frob2 = a * a + b * b + c * c + d * d;
  if (frob2 <= 0.0) return S(0.0);
  const S det = abs(a * d - b * c);
  const S disc = sqrt(frob2 * frob2 * (1.0 + 1e-12) - 4.0 * det * det);
  return 2.0 * det / (frob2 + disc);
}

}  // namespace obs_track
