// The statistics of a summary column (report/column_stats.hpp): the two-pass form that a table
// streams from disk gives, bit for bit, what column_stats gives the column held whole, NaNs and
// ties included.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "obs_track/report/column_stats.hpp"

using namespace obs_track;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("column statistics in two passes over many columns are those of each column held whole", "[report]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::mt19937_64 draw(7);
  std::normal_distribution<double> normal(3.0, 1e3);
  const std::size_t columns = 5, rows = 1001;
  std::vector<std::vector<double>> table(rows, std::vector<double>(columns));
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) table[r][c] = normal(draw);
  table[0][1] = nan;    // a NaN first: min_element and max_element keep it
  table[500][2] = nan;  // and inside
  for (auto& row : table) row[3] = 2.5;  // all ties
  ColumnStatsTwoPass pass(columns);
  for (const auto& row : table) pass.first(row.data());
  pass.end_first();
  for (const auto& row : table) pass.second(row.data());
  for (std::size_t c = 0; c < columns; ++c) {
    std::vector<double> column;
    for (const auto& row : table) column.push_back(row[c]);
    const ColumnStats whole = column_stats(column), streamed = pass.stats(c);
    INFO("column " << c);
    CHECK(whole.count == streamed.count);
    CHECK(same_bits(whole.mean, streamed.mean));
    CHECK(same_bits(whole.std, streamed.std));
    CHECK(same_bits(whole.min, streamed.min));
    CHECK(same_bits(whole.max, streamed.max));
  }
  CHECK(pass.stats(3).std == 0.0);
  CHECK(std::isnan(pass.stats(1).min));
}

TEST_CASE("column statistics of no values and of one", "[report]") {
  const ColumnStats none = column_stats({});
  CHECK(none.count == 0);
  CHECK(none.mean == 0.0);
  const ColumnStats one = column_stats({4.0});
  CHECK(one.count == 1);
  CHECK(one.mean == 4.0);
  CHECK(one.std == 0.0);
  CHECK(one.min == 4.0);
  CHECK(one.max == 4.0);
}
