#pragma once
// The distance between a set of runs and a published table (the paper's Table I, say): every
// cell compared on a log scale, so that a factor of two counts the same for a 0.003 m minimum
// and a 70 s score.
//
//   r_c = ln(max(ours_c, floor) / max(paper_c, floor))        one cell c
//   D   = sqrt(sum_c w_c r_c^2 / sum_c w_c)                    the table
//
// ours_c is the mean of the cell's column over the seeds. The floor guards the logarithm
// against zeros and negatives (a minimum tracking error that reads 0.0000 m): both sides are
// raised to it first. A cell with no value of ours (every run failed, or a non-finite mean)
// counts with r_c = kMissingCellLogRatio. exp(D) is the typical factor between ours and the paper.

#include <map>
#include <string>
#include <vector>

#include "obs_track/calibration/distance_params.hpp"

namespace obs_track::calibration {

struct Cell {
  std::string scenario, column;
  double paper = 0, ours = 0;  // ours: NaN when missing
  double weight = 1;
  double log_ratio = 0;  // r_c (signed: > 0 where ours is the larger)
};

struct TableDistance {
  std::vector<Cell> cells;  // in the order of `scenarios`, then `columns`
  double distance = 0;      // D
};

// The cells are every (scenario, column) for which `paper` has a value, scenarios in the order
// given, columns in the order given. Throws std::invalid_argument when no cell has weight > 0.
TableDistance table_distance(const TableValues& ours, const TableValues& paper, const std::vector<std::string>& scenarios,
                             const std::vector<std::string>& columns, const DistanceSettings& settings);

}  // namespace obs_track::calibration
