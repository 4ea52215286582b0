#pragma once
// Mean, sample standard deviation, min and max of one summary column over seeds.

#include <cstddef>
#include <vector>

namespace obs_track {

struct ColumnStats {
  double mean = 0, std = 0, min = 0, max = 0;
  int count = 0;
};

ColumnStats column_stats(const std::vector<double>& values);

// The same statistics of many columns at once, from rows seen twice in one order: a first pass
// for the sums, a second for the squared deviations about the mean, the min and the max. A
// caller that keeps its rows on disk (a table of a million seeds) streams them through it and
// gets, bit for bit, what column_stats gives each column held whole.
class ColumnStatsTwoPass {
 public:
  explicit ColumnStatsTwoPass(std::size_t columns);
  void first(const double* row);  // `columns` values
  void end_first();
  void second(const double* row);  // the same rows, in the same order
  ColumnStats stats(std::size_t column) const;

 private:
  std::size_t rows_ = 0, seen_again_ = 0;
  std::vector<double> sum_, mean_, squares_, min_, max_;
};

}  // namespace obs_track
