#include "obs_track/math/observability.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace obs_track {

template <int Rows, int Cols>
double inverse_condition_number(const Eigen::Matrix<double, Rows, Cols>& m) {
  using Matrix = Eigen::Matrix<double, Rows, Cols>;
  const auto s = Eigen::JacobiSVD<Matrix>(m).singularValues();
  if (s.size() == 0 || s[0] <= 0.0) return 0.0;
  return s[s.size() - 1] / s[0];
}

template double inverse_condition_number(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>&);
template double inverse_condition_number(const Eigen::Matrix<double, 6, 4>&);
template double inverse_condition_number(const Eigen::Matrix<double, 2, 2>&);

double inverse_condition_number_2x2(double a, double b, double c, double d) {
  // Singular values of [[a, b], [c, d]]: sigma_max * sigma_min = |det| and
  // sigma_max^2 + sigma_min^2 = ||M||_F^2.
  const double frob2 = a * a + b * b + c * c + d * d;
  if (frob2 <= 0.0) return 0.0;
  const double det = std::abs(a * d - b * c);
  const double disc = std::sqrt(std::max(0.0, frob2 * frob2 - 4.0 * det * det));
  const double smax2 = 0.5 * (frob2 + disc);
  // sigma_min = det / sigma_max avoids the cancellation in (frob2 - disc) / 2.
  return det / smax2;
}

double largest_eigenvalue_2x2(const Eigen::Matrix2d& m) {
  const double mean = 0.5 * (m(0, 0) + m(1, 1));
  const double half_diff = 0.5 * (m(0, 0) - m(1, 1));
  const double off = 0.5 * (m(0, 1) + m(1, 0));
  return mean + std::hypot(half_diff, off);
}

double inverse_condition_symmetric_2x2(const Eigen::Matrix2d& m) {
  const double mean = 0.5 * (m(0, 0) + m(1, 1));
  const double radius = std::hypot(0.5 * (m(0, 0) - m(1, 1)), 0.5 * (m(0, 1) + m(1, 0)));
  const double hi = mean + radius;
  if (hi <= 0.0) return 0.0;
  // lambda_min = det / lambda_max avoids the cancellation of mean - radius.
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return std::max(0.0, det / hi) / hi;
}

}  // namespace obs_track
