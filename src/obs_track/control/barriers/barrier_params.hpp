#pragma once
// The CBF filter's parameters (the filter section): its class-K gain, the registered barriers'
// parameters (barrier_kind.hpp: each can be switched on alone or beside the others; the filter
// enforces all that are enabled in one QP) and its solver's settings. That at least one barrier
// is enabled under filter.type cbf is a check after reading.

#include "obs_track/control/barriers/barrier_kind.hpp"
#include "obs_track/control/cbf_solver_params.hpp"
#include "obs_track/scenario/part_slots.hpp"

namespace obs_track {

// The parameters of every registered barrier, one slot each in list order, type-erased so that
// the scenario type does not include every part: of<Part>() is the part's Params (its own code
// and the registry's loops name it; barrier_registry.hpp's for_each_barrier visits them all).
// Each starts at its Params' defaults (barrier_registry.cpp).
struct BarrierParams : PartSlots<kBarrierCount> {
  BarrierParams();

  template <class Part>
  typename Part::Params& of() {
    return at<typename Part::Params>(index_of(barrier_kind_of<Part>()));
  }
  template <class Part>
  const typename Part::Params& of() const {
    return at<typename Part::Params>(index_of(barrier_kind_of<Part>()));
  }
};

struct CbfParams {
  double gamma = 0.1;  // linear class-K gain alpha(B) = gamma B, 1/s (glider default 0.5)
  BarrierParams barriers;  // det_op alone by default: the paper's filter
  CbfSolverParams solver;
};

}  // namespace obs_track
