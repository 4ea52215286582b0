#pragma once
// Table III's pairs among a list of scenarios: per vehicle, the observability-optimising MPC
// (no filter) and a CBF case, all under output feedback (paper Section IV-E).

#include <vector>

#include "obs_track/scenario/scenario.hpp"

namespace obs_track {

struct ComparisonPair {
  VehicleKind vehicle;
  int optimize = -1, cbf = -1;  // indices into the scenario list
};

// The pairs, in order of first appearance; empty unless every scenario belongs to exactly one
// complete pair.
std::vector<ComparisonPair> find_comparison_pairs(const std::vector<Scenario>& scenarios);

// The paper's T3 (Section IV-E): the CBF run's time over the MPC run's, 0.75 for the unicycle
// and 0.05 for the glider.
double paper_run_time_ratio(VehicleKind vehicle);

}  // namespace obs_track
