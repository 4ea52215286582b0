#pragma once
// The CBF filter's parameters (the filter section): its class-K gain, the registered barriers'
// parameters (barrier_registry.hpp: each can be switched on alone or beside the others; the
// filter enforces all that are enabled in one QP) and its solver's settings. That at least one
// barrier is enabled under filter.type cbf is a check after reading.

#include "obs_track/control/barriers/barrier_registry.hpp"
#include "obs_track/control/cbf_solver_params.hpp"

namespace obs_track {

struct CbfParams {
  double gamma = 0.1;  // linear class-K gain alpha(B) = gamma B, 1/s (glider default 0.5)
  BarrierParams barriers;  // det_op alone by default: the paper's filter
  CbfSolverParams solver;
};

}  // namespace obs_track
