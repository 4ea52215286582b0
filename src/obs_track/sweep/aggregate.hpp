#pragma once
// aggregate.csv: per grid point (the runs that differ only in their seed), for every metric,
// the mean, the sample standard deviation, the 95 % confidence interval of the mean (Student's
// t with n - 1 degrees of freedom) and the min and max over the runs that finished ok:
//   group,<varied keys>,runs,ok,failed,<metric>_mean,<metric>_std,<metric>_ci95_lo,
//   <metric>_ci95_hi,<metric>_min,<metric>_max,...
// A statistic that needs more runs than there are (std and interval need two) is empty. A sweep
// of teams has its numbers (runs_table.hpp: result_column_names); a tracker column of a grid
// point whose team is smaller is nan.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/io/spill_file.hpp"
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

// aggregate.csv a grid point at a time, for a sweep too large to hold: header() once, then for each
// grid point in order, add() for each of its runs and end_group() after its last. The ok runs'
// metrics wait in a nameless file (io/spill_file.hpp) in `spill_dir` for the two passes of their
// statistics, so memory does not grow with the runs of a grid point; the statistics are, bit for
// bit, summarize()'s.
class AggregateCsvWriter {
 public:
  explicit AggregateCsvWriter(const std::filesystem::path& spill_dir);
  std::string header(const SweepPlan& plan) const;
  void add(const RunRow& row);
  // The grid point's row of aggregate.csv.
  std::string end_group(const SweepPlan& plan, std::size_t group);

 private:
  std::filesystem::path spill_dir_;
  std::optional<io::SpillFile> values_;
  std::size_t runs_ = 0, ok_ = 0;
};

}  // namespace obs_track::sweep
