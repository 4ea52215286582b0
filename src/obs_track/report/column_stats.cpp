#include "obs_track/report/column_stats.hpp"

#include <cmath>

namespace obs_track {

ColumnStats column_stats(const std::vector<double>& v) {
  ColumnStatsTwoPass pass(1);
  for (const double& x : v) pass.first(&x);
  pass.end_first();
  for (const double& x : v) pass.second(&x);
  return pass.stats(0);
}

ColumnStatsTwoPass::ColumnStatsTwoPass(std::size_t columns)
    : sum_(columns, 0.0), mean_(columns, 0.0), squares_(columns, 0.0), min_(columns, 0.0), max_(columns, 0.0) {}

void ColumnStatsTwoPass::first(const double* row) {
  for (std::size_t c = 0; c < sum_.size(); ++c) sum_[c] += row[c];
  ++rows_;
}

void ColumnStatsTwoPass::end_first() {
  for (std::size_t c = 0; c < sum_.size(); ++c) mean_[c] = rows_ ? sum_[c] / static_cast<double>(rows_) : 0.0;
}

void ColumnStatsTwoPass::second(const double* row) {
  for (std::size_t c = 0; c < sum_.size(); ++c) {
    const double x = row[c];
    squares_[c] += (x - mean_[c]) * (x - mean_[c]);
    // As std::min_element and std::max_element: the first of the least (greatest) kept, so that
    // a NaN among the values has the effect it had when the column was held whole.
    if (seen_again_ == 0 || x < min_[c]) min_[c] = x;
    if (seen_again_ == 0 || max_[c] < x) max_[c] = x;
  }
  ++seen_again_;
}

ColumnStats ColumnStatsTwoPass::stats(std::size_t c) const {
  ColumnStats s;
  s.count = static_cast<int>(rows_);
  if (rows_ == 0) return s;
  s.mean = mean_[c];
  s.std = rows_ > 1 ? std::sqrt(squares_[c] / static_cast<double>(rows_ - 1)) : 0.0;
  s.min = min_[c];
  s.max = max_[c];
  return s;
}

}  // namespace obs_track
