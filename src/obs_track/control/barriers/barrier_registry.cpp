#include "obs_track/control/barriers/barrier_registry.hpp"

#include <array>

#include "obs_track/control/barrier.hpp"
#include "obs_track/control/barriers/barrier_facts.hpp"

namespace obs_track {

BarrierParams::BarrierParams() {
#define OBS_TRACK_BARRIER_SLOT(name, Part) slots[index_of(BarrierKind::name)] = Part::Params{};
  OBS_TRACK_BARRIERS(OBS_TRACK_BARRIER_SLOT)
#undef OBS_TRACK_BARRIER_SLOT
}

const BarrierFacts& facts_of(BarrierKind kind) {
  static const std::array<BarrierFacts, kBarrierCount> facts = [] {
    std::array<BarrierFacts, kBarrierCount> a{};
    for (const BarrierKind k : kBarrierKinds) {
      a[index_of(k)] = visit_barrier(k, []<class Part>(Part) {
        BarrierFacts f;
        f.description = Part::description;
        f.range_bound = Part::range_bound;
        f.needs = Part::needs;
        if constexpr (requires { Part::needs_team; }) f.needs_team = Part::needs_team;
        return f;
      });
    }
    return a;
  }();
  return facts[index_of(kind)];
}

void set_enabled(BarrierParams& b, BarrierKind kind, bool enabled) {
  for_each_barrier(b, [&](auto, BarrierKind k, auto& p) {
    if (k == kind) p.enabled = enabled;
  });
}

std::vector<BarrierKind> enabled_barriers(const BarrierParams& b) {
  std::vector<BarrierKind> out;
  for_each_barrier(b, [&](auto, BarrierKind kind, const auto& p) {
    if (p.enabled) out.push_back(kind);
  });
  return out;
}

std::vector<BarrierKind> enabled_team_barriers(const BarrierParams& b) {
  std::vector<BarrierKind> out;
  for (const BarrierKind kind : enabled_barriers(b))
    if (needs_team(kind)) out.push_back(kind);
  return out;
}

bool any_enabled(const BarrierParams& b) { return !enabled_barriers(b).empty(); }

std::vector<BarrierKind> unsupported_barriers(const VehicleCapabilities& capabilities, const BarrierParams& b) {
  std::vector<BarrierKind> out;
  for (const BarrierKind kind : enabled_barriers(b))
    if (!has(capabilities, needs_of(kind))) out.push_back(kind);
  return out;
}

std::vector<DistanceBound> enabled_distance_bounds(const BarrierParams& b) {
  std::vector<DistanceBound> out;
  for_each_barrier(b, [&]<class Part>(Part, BarrierKind kind, const typename Part::Params& p) {
    if constexpr (Part::range_bound != RangeBound::none) {
      if (p.enabled) out.push_back({kind, Part::range_bound, p.distance, p.buffer});
    }
  });
  return out;
}

std::vector<BarrierLoop> enabled_barrier_loops(const BarrierParams& b) {
  std::vector<BarrierLoop> out;
  for_each_barrier(b, [&]<class Part>(Part, BarrierKind kind, const typename Part::Params& p) {
    if constexpr (requires { Part::work_per_sample(p); }) {
      if (p.enabled) out.push_back({kind, Part::work_per_sample(p)});
    }
  });
  return out;
}

std::vector<std::unique_ptr<Barrier>> build_enabled_barriers(const BarrierParams& b, const BarrierBuildContext& context) {
  std::vector<std::unique_ptr<Barrier>> list;
  for_each_barrier(b, [&]<class Part>(Part, BarrierKind, const typename Part::Params& p) {
    if (p.enabled) list.push_back(Part::build(p, context));
  });
  return list;
}

}  // namespace obs_track
