#pragma once
// One slot per registered part of a kind (a barrier, a nominal controller), each holding that
// part's parameters type-erased, so that the scenario type composes every part's parameters
// without including their headers: a part's own code names its parameter type, the registry's
// loops visit every slot, and nothing else recompiles when one part's parameters change.

#include <algorithm>
#include <any>
#include <array>
#include <cstddef>

namespace obs_track {

template <std::size_t N>
struct PartSlots {
  // The parameters in slot i, of type T: asking for another type is a logic error
  // (std::bad_any_cast).
  template <class T>
  T& at(std::size_t i) {
    return std::any_cast<T&>(slots[i]);
  }
  template <class T>
  const T& at(std::size_t i) const {
    return std::any_cast<const T&>(slots[i]);
  }

  std::array<std::any, N> slots;
};

// Whether `kind` is in a part's list (a vehicle's nominal controllers or estimators).
template <class Kind, std::size_t N>
constexpr bool listed(const std::array<Kind, N>& kinds, Kind kind) {
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

}  // namespace obs_track
