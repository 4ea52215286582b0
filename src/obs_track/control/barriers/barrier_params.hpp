#pragma once
// The CBF filter's parameters (the filter section): its class-K gain, the registered barriers'
// parameters (barrier_kind.hpp: each can be switched on alone or beside the others; the filter
// enforces all that are enabled in one QP) and its solver's settings. That at least one barrier
// is enabled under filter.type cbf is a check after reading.

#include "obs_track/control/barriers/barrier_kind.hpp"
#include "obs_track/control/cbf_solver_params.hpp"
#include "obs_track/scenario/part_slots.hpp"

#include <cstddef>
#include <typeinfo>

namespace obs_track {

// The parameters of every registered barrier, one slot each in list order, type-erased so that
// the scenario type does not include every part: of<Part>() is the part's Params (its own code
// and the registry's loops name it; barrier_registry.hpp's for_each_barrier visits them all).
// Each starts at its Params' defaults (barrier_registry.cpp).
//
// of<T>() takes the part (T::Params, its slot from the list) or the parameters type itself (the
// slot holding that type: each part's parameters are a type of their own), so that code which
// only sets a barrier's values names its <name>_barrier_params.hpp, not its part.
struct BarrierParams : PartSlots<kBarrierCount> {
  BarrierParams();

  template <class T>
  auto& of() {
    if constexpr (requires { typename T::Params; }) return at<typename T::Params>(index_of(barrier_kind_of<T>()));
    else return at<T>(slot_holding<T>());
  }
  template <class T>
  const auto& of() const {
    if constexpr (requires { typename T::Params; }) return at<typename T::Params>(index_of(barrier_kind_of<T>()));
    else return at<T>(slot_holding<T>());
  }

 private:
  // The slot whose parameters are a T (when none, the last slot, which holds another type, so that
  // at() throws bad_any_cast).
  template <class T>
  std::size_t slot_holding() const {
    for (std::size_t i = 0; i < slots.size(); ++i)
      if (slots[i].type() == typeid(T)) return i;
    return slots.size() - 1;
  }
};

struct CbfParams {
  double gamma = 0.1;  // linear class-K gain alpha(B) = gamma B, 1/s (glider default 0.5)
  BarrierParams barriers;  // det_op alone by default: the paper's filter
  CbfSolverParams solver;
};

}  // namespace obs_track
