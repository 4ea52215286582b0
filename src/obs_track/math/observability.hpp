#pragma once
// Observability measures of a (possibly rectangular) observability matrix.

#include <Eigen/Core>

namespace obs_track {

// sigma_min / sigma_max in [0, 1] (the paper's C^{-1}); 0 for the zero matrix.
double inverse_condition_number(const Eigen::MatrixXd& observability_matrix);

// The same for a 2x2 matrix in closed form (the per-step O_p of Eq. 15 and Eq. 22).
double inverse_condition_number_2x2(double a, double b, double c, double d);

}  // namespace obs_track
