#include "obs_track/control/slsqp_solve.hpp"

#include <algorithm>

namespace obs_track {

SolverReport solve_keeping_admissible(nlopt::opt& opt, std::vector<double>& x, const std::vector<double>& lower,
                                      const std::vector<double>& upper) {
  const std::vector<double> start = x;
  SolverReport report;
  double value = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, value);
    report.status = r == nlopt::MAXEVAL_REACHED ? SolverStatus::max_evaluations : SolverStatus::converged;
  } catch (const nlopt::roundoff_limited&) {
    // x holds the best point found: good enough at this precision.
    report.status = SolverStatus::roundoff;
  } catch (const std::exception&) {
    x = start;  // keep the warm start, which is admissible
    report.status = SolverStatus::failed;
  }
  report.evaluations = opt.get_numevals();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  return report;
}

}  // namespace obs_track
