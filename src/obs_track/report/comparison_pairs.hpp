#pragma once
// Table III's pairs among a list of scenarios: per vehicle, the observability-optimising MPC
// (no filter) and a CBF case, all under output feedback (paper Section IV-E).

#include <string>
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
// and 0.05 for the glider; 0 for a vehicle the paper does not fly (Part::paper_run_time_ratio).
double paper_run_time_ratio(VehicleKind vehicle);
// The paper's table of the comparison for the vehicle ("T1" unicycle, "T2" glider), or nullptr.
const char* comparison_table(VehicleKind vehicle);
// The paper's ratio as the reports print it: "0.75", or "none (not in the paper)".
std::string paper_run_time_text(VehicleKind vehicle);

}  // namespace obs_track
