#pragma once
// Quantiles of the chi-square distribution, for the consistency bands of NEES and NIS
// (docs/model/scores.md, "Consistency"): the two-sided 95 % band of the mean of N independent
// chi-square(n) draws is [q(0.025, N n), q(0.975, N n)] / N.

namespace obs_track {

// P(X <= x) for X ~ chi-square(dof), dof > 0: the regularized lower incomplete gamma P(dof/2, x/2).
double chi_square_cdf(double x, double dof);

// The p-quantile (0 < p < 1) of chi-square(dof): Wilson-Hilferty's start, then Newton on the
// cdf to a relative 1e-12.
double chi_square_quantile(double p, double dof);

}  // namespace obs_track
