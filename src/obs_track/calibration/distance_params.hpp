#pragma once
// The table distance's settings (a calibration file's `distance:` section) and the table of
// values it compares, plain values: the file's reader (io/calibration_file.cpp) names them
// without the distance itself (table_distance.hpp).

#include <map>
#include <string>

namespace obs_track::calibration {

// scenario name -> column -> value, as report/paper_values.hpp reads the paper's CSV.
using TableValues = std::map<std::string, std::map<std::string, double>>;

// A missing cell's |ln ratio|: a factor of e^10 (about 22000), worse than any cell that ran.
inline constexpr double kMissingCellLogRatio = 10.0;

struct DistanceSettings {
  double floor = 1e-3;                    // in the cells' units (m, s)
  std::map<std::string, double> weights;  // column -> weight; a column not listed weighs 1
  double weight_of(const std::string& column) const;
};

}  // namespace obs_track::calibration
