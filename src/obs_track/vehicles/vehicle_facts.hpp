#pragma once
// What the rest of the program asks of a registered vehicle without including its part: the
// flags and hooks of its Part (vehicles/vehicle_registry.hpp), gathered once in
// vehicle_facts.cpp. The reports, the work limits and the scenario's defaults go through these,
// so that a change to one part recompiles its own folder and the few files that declare its
// keys or build its runs, not everything that prints a table.

#include <vector>

#include "obs_track/control/barriers/barrier_part.hpp"
#include "obs_track/vehicles/vehicle_kind.hpp"

namespace obs_track {

struct Claim;
struct Scenario;

struct VehicleFacts {
  // Part::input_count and Part::capabilities: its inputs (which size the filter's QP) and what
  // it offers the barriers that need more than the interface (control/barriers/barrier_part.hpp).
  int input_count = 0;
  VehicleCapabilities capabilities;
  // Part::integrated_prediction: its observability MPC predicts with an integrator whose
  // substeps the work limit counts (scenario/run_work.cpp).
  bool integrated_prediction = false;
  // Part::comparison_table and Part::paper_run_time_ratio: its Table-III-style comparison's
  // label and the paper's CBF / MPC run-time ratio (report/comparison_pairs.cpp).
  const char* comparison_table = "";
  double paper_run_time_ratio = 0.0;
  // Part::table_claims: the claims its four cases' table checks (report/paper_claims.cpp).
  const std::vector<Claim>& (*table_claims)() = nullptr;
  // Sets s.vehicle_spec to the Part's Spec{} and applies Part::defaults (default_scenario).
  void (*set_defaults)(Scenario& s) = nullptr;
};

const VehicleFacts& facts_of(VehicleKind kind);

}  // namespace obs_track
