#include "obs_track/vehicles/vehicle_facts.hpp"

#include <array>

#include "obs_track/report/comparison_pairs.hpp"
#include "obs_track/report/paper_claims.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/vehicles/vehicle_registry.hpp"

namespace obs_track {

namespace {

template <class Part>
VehicleFacts facts_for() {
  VehicleFacts f;
  f.input_count = Part::input_count;
  f.capabilities = Part::capabilities;
  f.integrated_prediction = Part::integrated_prediction;
  f.comparison_table = Part::comparison_table;
  f.paper_run_time_ratio = Part::paper_run_time_ratio;
  f.table_claims = &Part::table_claims;
  f.set_defaults = [](Scenario& s) {
    s.vehicle_spec = typename Part::Spec{};
    Part::defaults(s);
  };
  return f;
}

}  // namespace

const VehicleFacts& facts_of(VehicleKind kind) {
  static const std::array<VehicleFacts, kVehicleKinds.size()> facts = [] {
    std::array<VehicleFacts, kVehicleKinds.size()> a{};
    for (std::size_t i = 0; i < kVehicleKinds.size(); ++i)
      a[i] = visit_vehicle(kVehicleKinds[i], []<class Part>(Part) { return facts_for<Part>(); });
    return a;
  }();
  return facts[static_cast<std::size_t>(kind)];
}

// The reports' questions by vehicle (declared in report/), answered here, above the parts, so that
// the reports include none of them.
const std::vector<Claim>& table_claims(VehicleKind vehicle) { return facts_of(vehicle).table_claims(); }
double paper_run_time_ratio(VehicleKind vehicle) { return facts_of(vehicle).paper_run_time_ratio; }
const char* comparison_table(VehicleKind vehicle) { return facts_of(vehicle).comparison_table; }

}  // namespace obs_track
