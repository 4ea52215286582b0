#pragma once
// Mean, sample standard deviation, min and max of one summary column over seeds.

#include <vector>

namespace obs_track {

struct ColumnStats {
  double mean = 0, std = 0, min = 0, max = 0;
  int count = 0;
};

ColumnStats column_stats(const std::vector<double>& values);

}  // namespace obs_track
