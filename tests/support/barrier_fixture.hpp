#pragma once
// A barrier's fixture for the contracts stamped out over every vehicle x barrier pair
// (tests/control/barriers/test_barrier_contract.cpp): the barrier built twice, with its class-K
// terms off (gamma 0, no margin, buffer or rate, so that its condition is h's derivative of its
// relative degree itself) and with them on as in a run (a margin and rates that make it bind),
// and its relative degree. Each barrier registers its own beside its tests
// (tests/control/barriers/<name>_fixture.cpp), so that adding a barrier touches no shared test
// file:
//   const test::BarrierFixtureRegistration registered{{"name", make, binding, degree}};
// The contract's first test case fails until every registered barrier (kBarrierKinds) has one.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "obs_track/control/barrier.hpp"
#include "vehicle_fixture.hpp"

namespace obs_track::test {

struct BarrierFixture {
  using Make = std::function<std::unique_ptr<Barrier>(const VehicleFixture&, BarrierSoftness)>;
  std::string name;
  Make make;     // class-K terms off
  Make binding;  // class-K terms on
  int degree;    // 0: not checked against the plant's motion (covariance: P follows its model)
};

inline std::vector<BarrierFixture>& registered_barrier_fixtures() {
  static std::vector<BarrierFixture> fixtures;
  return fixtures;
}

struct BarrierFixtureRegistration {
  explicit BarrierFixtureRegistration(std::vector<BarrierFixture> fixtures) {
    for (BarrierFixture& f : fixtures) registered_barrier_fixtures().push_back(std::move(f));
  }
};

}  // namespace obs_track::test
