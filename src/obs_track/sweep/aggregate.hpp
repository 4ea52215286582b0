#pragma once
// aggregate.csv: per grid point (the runs that differ only in their seed), for every metric,
// the mean, the sample standard deviation, the 95 % confidence interval of the mean (Student's
// t with n - 1 degrees of freedom) and the min and max over the runs that finished ok:
//   group,<varied keys>,runs,ok,failed,<metric>_mean,<metric>_std,<metric>_ci95_lo,
//   <metric>_ci95_hi,<metric>_min,<metric>_max,...
// A statistic that needs more runs than there are (std and interval need two) is empty.

#include <string>
#include <vector>

#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/sweep/runs_table.hpp"

namespace obs_track::sweep {

// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom: exact to 9 digits up
// to 30, a Cornish-Fisher expansion beyond (error below 1e-6 there).
double student_t_975(std::size_t dof);

struct MetricSummary {
  std::size_t count = 0;
  double mean = 0, std = 0, ci95_lo = 0, ci95_hi = 0, min = 0, max = 0;
};
MetricSummary summarize(const std::vector<double>& values);

// rows[i] is run i's row (status missing for a run without a result).
std::string aggregate_csv(const SweepPlan& plan, const std::vector<RunRow>& rows);

}  // namespace obs_track::sweep
