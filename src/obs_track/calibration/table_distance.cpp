#include "obs_track/calibration/table_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace obs_track::calibration {

double DistanceSettings::weight_of(const std::string& column) const {
  const auto it = weights.find(column);
  return it == weights.end() ? 1.0 : it->second;
}

TableDistance table_distance(const TableValues& ours, const TableValues& paper, const std::vector<std::string>& scenarios,
                             const std::vector<std::string>& columns, const DistanceSettings& settings) {
  TableDistance out;
  double weighted = 0.0, weights = 0.0;
  for (const std::string& scenario : scenarios) {
    const auto p = paper.find(scenario);
    if (p == paper.end()) continue;
    const auto o = ours.find(scenario);
    for (const std::string& column : columns) {
      const auto pv = p->second.find(column);
      if (pv == p->second.end()) continue;
      Cell cell{scenario, column, pv->second, std::numeric_limits<double>::quiet_NaN(), settings.weight_of(column), 0.0};
      if (o != ours.end())
        if (const auto ov = o->second.find(column); ov != o->second.end()) cell.ours = ov->second;
      if (std::isfinite(cell.ours))
        cell.log_ratio = std::log(std::max(cell.ours, settings.floor) / std::max(cell.paper, settings.floor));
      else
        cell.log_ratio = kMissingCellLogRatio;
      weighted += cell.weight * cell.log_ratio * cell.log_ratio;
      weights += cell.weight;
      out.cells.push_back(std::move(cell));
    }
  }
  if (!(weights > 0.0)) throw std::invalid_argument("the distance has no cell of positive weight");
  out.distance = std::sqrt(weighted / weights);
  return out;
}

}  // namespace obs_track::calibration
