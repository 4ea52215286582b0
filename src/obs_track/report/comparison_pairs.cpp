#include "obs_track/report/comparison_pairs.hpp"

#include <algorithm>
#include <cstdio>

namespace obs_track {

std::vector<ComparisonPair> find_comparison_pairs(const std::vector<Scenario>& scenarios) {
  std::vector<ComparisonPair> pairs;
  for (int i = 0; i < static_cast<int>(scenarios.size()); ++i) {
    const Scenario& s = scenarios[static_cast<std::size_t>(i)];
    if (s.feedback != FeedbackKind::output) return {};
    const bool optimize = s.nominal == NominalKind::observability_mpc && s.filter == FilterKind::none;
    const bool cbf = s.nominal != NominalKind::observability_mpc && s.filter == FilterKind::cbf;
    if (!optimize && !cbf) return {};
    auto pair = std::find_if(pairs.begin(), pairs.end(), [&](const ComparisonPair& p) { return p.vehicle == s.vehicle; });
    if (pair == pairs.end()) pair = pairs.insert(pairs.end(), ComparisonPair{s.vehicle});
    int& slot = optimize ? pair->optimize : pair->cbf;
    if (slot >= 0) return {};
    slot = i;
  }
  for (const ComparisonPair& p : pairs)
    if (p.optimize < 0 || p.cbf < 0) return {};
  return pairs;
}

std::string paper_run_time_text(VehicleKind vehicle) {
  if (comparison_table(vehicle) == nullptr) return "none (not in the paper)";
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.2f", paper_run_time_ratio(vehicle));
  return ratio;
}

}  // namespace obs_track
