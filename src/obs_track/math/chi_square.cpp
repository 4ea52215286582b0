#include "obs_track/math/chi_square.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace obs_track {

namespace {

// The regularized lower incomplete gamma P(a, x): its series below a + 1, its continued fraction
// (Lentz's method) for Q = 1 - P above, each to rounding.
double lower_gamma_regularized(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-17) break;
    }
    return sum * std::exp(log_prefix);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(log_prefix) * h;
}

// The standard normal quantile by Newton on erfc from a rough start (p in (0, 1)).
double normal_quantile(double p) {
  double z = p < 0.5 ? -std::sqrt(-2.0 * std::log(p)) : std::sqrt(-2.0 * std::log(1.0 - p));
  z = z * 0.8;  // a start inside the basin of Newton's method for the tails used here
  for (int i = 0; i < 100; ++i) {
    const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * 3.14159265358979323846);
    const double step = (cdf - p) / pdf;
    z -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(z))) break;
  }
  return z;
}

}  // namespace

double chi_square_cdf(double x, double dof) { return lower_gamma_regularized(0.5 * dof, 0.5 * x); }

double chi_square_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0 && dof > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double z = normal_quantile(p);
  const double h = 2.0 / (9.0 * dof);
  double x = dof * std::pow(std::max(1e-3, 1.0 - h + z * std::sqrt(h)), 3.0);
  const double a = 0.5 * dof;
  for (int i = 0; i < 200; ++i) {
    const double f = chi_square_cdf(x, dof) - p;
    // The chi-square(dof) density at x.
    const double pdf = std::exp((a - 1.0) * std::log(x) - 0.5 * x - a * std::log(2.0) - std::lgamma(a));
    if (!(pdf > 0.0)) break;
    double next = x - f / pdf;
    if (next <= 0.0) next = 0.5 * x;  // stay in the support
    const bool done = std::abs(next - x) <= 1e-12 * x;
    x = next;
    if (done) break;
  }
  return x;
}

}  // namespace obs_track
