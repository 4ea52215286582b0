// The barrier contract, stamped out over every vehicle x barrier pair: a barrier is written once
// against the vehicle's relative motion, so each pair must hold
// - the condition's input dependence (drift, gain, curvature) equals the derivative of h along
//   the vehicle's true motion (its plant, the input held, the target moving with constant
//   acceleration), by central finite differences at a small step;
// - the filter's per-barrier report is the condition evaluated at the input it applied;
// - a soft barrier's reported slack is what its condition lacks at that input (and a hard one
//   reports none).
// Each vehicle registers its fixture beside its own tests (test::VehicleFixtureRegistration,
// tests/vehicles/<name>/), each barrier its fixture beside its own (test::BarrierFixtureRegistration,
// tests/control/barriers/<name>_fixture.cpp); the first test case fails until every registered
// vehicle (kVehicleKinds) and every registered barrier (kBarrierKinds) has its fixture.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "obs_track/control/barriers/barrier_facts.hpp"
#include "obs_track/vehicles/vehicle_facts.hpp"
#include "obs_track/sim/rk4_step.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/io/declared_keys.hpp"
#include "barrier_fixture.hpp"
#include "barrier_test_support.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

using namespace obs_track;

namespace {

using test::Sample;
using test::VehicleFixture;

// Every vehicle's fixture, registered beside its own tests (tests/support/vehicle_fixture.hpp).
const std::vector<VehicleFixture>& vehicle_fixtures() { return test::registered_vehicle_fixtures(); }

using test::BarrierFixture;

// Whether the vehicle offers what the barrier needs (its Part::capabilities, the barrier part's
// `needs`): a pair that cannot be built is reported as skipped, not checked.
bool supported(const std::string& vehicle, const std::string& barrier) {
  for (const VehicleKind v : kVehicleKinds) {
    if (vehicle != to_string(v)) continue;
    for (const BarrierKind b : kBarrierKinds) {
      if (barrier != to_string(b)) continue;
      return has(facts_of(v).capabilities, needs_of(b));
    }
  }
  return true;
}

// Every barrier's fixture, registered beside its own tests (tests/support/barrier_fixture.hpp).
const std::vector<BarrierFixture>& barrier_fixtures() { return test::registered_barrier_fixtures(); }

// The feedback a controller sees at true state x (noise-free measurements, state feedback).
Feedback feedback_at(const VehicleFixture& v, const Eigen::VectorXd& x, const TargetState& target,
                     const Eigen::MatrixXd& covariance) {
  const RelativeKinematics rel = v.vehicle->relative(x, target);
  Feedback fb{0.0, v.vehicle->feedback_state(rel.position, v.vehicle->measure(x, target)), target, covariance};
  return fb;
}

// The true state and the target tau seconds on (or back), u held: RK4 on the plant.
std::pair<Eigen::VectorXd, TargetState> moved(const VehicleFixture& v, const Sample& s, double tau) {
  std::unique_ptr<Plant> plant = v.vehicle->make_plant();
  plant->hold(s.u);
  Eigen::VectorXd x = s.x;
  plant->begin_segment(0.0, x.data());
  const int n = 20;
  const double h = tau / n;
  const int m = static_cast<int>(x.size());
  Rk4Workspace rk4(m);
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    rk4_step(*plant, t, h, x, rk4);
  }
  TargetState target = s.target;
  target.position += tau * s.target.velocity + 0.5 * tau * tau * s.target.acceleration;
  target.velocity += tau * s.target.acceleration;
  return {x, target};
}

}  // namespace

TEST_CASE("barrier contract: the fixtures cover every registered vehicle and every declared barrier",
          "[barriers][contract]") {
  std::set<std::string> vehicles, registered_vehicles;
  for (const VehicleFixture& v : vehicle_fixtures()) {
    vehicles.insert(v.name);
    CHECK(std::string(v.vehicle->name()) == v.name);
  }
  for (const VehicleKind kind : kVehicleKinds) registered_vehicles.insert(to_string(kind));
  CHECK(vehicles == registered_vehicles);
  // Every registered barrier (control/barriers/barrier_registry.hpp), and the same names as the
  // filter.barriers sections the schema declares.
  std::set<std::string> barriers, registered_barriers, declared_barriers;
  for (const BarrierFixture& b : barrier_fixtures()) barriers.insert(b.name);
  for (const BarrierKind kind : kBarrierKinds) registered_barriers.insert(to_string(kind));
  const std::string prefix = "filter.barriers.", suffix = ".enabled";
  for (const io::DeclaredKey& key : io::declared_keys()) {
    const std::string& k = key.key;
    if (k.size() > prefix.size() + suffix.size() && k.rfind(prefix, 0) == 0 &&
        k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0)
      declared_barriers.insert(k.substr(prefix.size(), k.size() - prefix.size() - suffix.size()));
  }
  CHECK(registered_barriers.size() >= 4);
  CHECK(barriers == registered_barriers);
  CHECK(declared_barriers == registered_barriers);
}

// Each pair in its own section, so that every failing pair is reported, not the first only.
TEST_CASE("barrier contract: every vehicle x barrier pair", "[barriers][contract]") {
  int pair = 0;
  for (const VehicleFixture& v : vehicle_fixtures()) {
    for (const BarrierFixture& b : barrier_fixtures()) {
      DYNAMIC_SECTION("vehicle " << v.name << ", barrier " << b.name << " #" << ++pair) {
        if (!supported(v.name, b.name)) {
          WARN("skipped: vehicle " << v.name << " lacks what barrier " << b.name << " needs");
          continue;
        }
        const std::unique_ptr<Barrier> barrier = b.make(v, BarrierSoftness{});
        REQUIRE(std::string(barrier->name()) == b.name);
        test::RandomPoints rng(1234);
        int checked = 0;
        for (int trial = 0; trial < 40; ++trial) {
          const Sample s = v.draw(rng);
          const Feedback fb = feedback_at(v, s.x, s.target, v.covariance);
          const BarrierCondition c = test::condition_at(*barrier, *v.vehicle, fb);
          REQUIRE(c.gain.size() == s.u.size());
          REQUIRE((c.affine() || (c.curvature.rows() == s.u.size() && c.curvature.cols() == s.u.size())));
          REQUIRE(std::isfinite(c.at(s.u)));
          if (b.degree == 0) continue;
          // h along the true motion with u held.
          auto h_at = [&](double tau) {
            const auto [x, target] = moved(v, s, tau);
            return test::condition_at(*barrier, *v.vehicle, feedback_at(v, x, target, v.covariance)).value;
          };
          // inverse_condition is not differentiable at D = 0 or c = 1: keep away from both.
          if (b.name == "inverse_condition" && (c.value < 1e-2 || c.value > 0.98)) continue;
          const double e = b.degree == 1 ? 0.1 * v.step : v.step;  // the second difference needs the larger step
          const double numeric = b.degree == 1 ? (h_at(e) - h_at(-e)) / (2 * e)
                                               : (h_at(e) - 2 * h_at(0.0) + h_at(-e)) / (e * e);
          INFO("trial " << trial << " h " << c.value << " condition " << c.at(s.u) << " numeric " << numeric);
          REQUIRE(c.value == Approx(h_at(0.0)).epsilon(1e-12).margin(1e-15));
          REQUIRE(c.at(s.u) == Approx(numeric).epsilon(1e-4).margin(1e-6 * (1.0 + std::abs(c.value))));
          ++checked;
        }
        if (b.degree != 0) CHECK(checked >= 20);
      }
    }
  }
}

TEST_CASE("barrier contract: the report is the condition at the applied input, a soft one's slack what it lacks",
          "[barriers][contract][filter]") {
  int pair = 0;
  for (const VehicleFixture& v : vehicle_fixtures()) {
    for (const BarrierFixture& b : barrier_fixtures()) {
      for (const bool soft : {false, true}) {
        DYNAMIC_SECTION("vehicle " << v.name << ", barrier " << b.name << (soft ? " (soft)" : " (hard)") << " #" << ++pair) {
          if (!supported(v.name, b.name)) {
            WARN("skipped: vehicle " << v.name << " lacks what barrier " << b.name << " needs");
            continue;
          }
          // Class-K terms on, as in a run: a margin and rates that make the barrier bind.
          BarrierList list;
          list.push_back(b.binding(v, BarrierSoftness{soft, 10.0}));
          CbfSolverParams settings;
          settings.weighting = v.weighting;
          CbfFilter filter(std::move(list), *v.vehicle, settings);
          test::RandomPoints rng(77);
          int changed = 0;
          for (int trial = 0; trial < 30; ++trial) {
            const Sample s = v.draw(rng);
            const Feedback fb = feedback_at(v, s.x, s.target, v.covariance);
            const InputBox box = v.vehicle->input_box(fb, 0.2);
            const Eigen::VectorXd u_nom = s.u.cwiseMax(box.lower).cwiseMin(box.upper);
            const FilterResult r = filter.filter(fb, box, u_nom);
            const BarrierCondition& c = filter.last_conditions()[0];
            REQUIRE(r.barriers.size() == 1);
            REQUIRE((r.u.array() >= box.lower.array() - 1e-12).all());
            REQUIRE((r.u.array() <= box.upper.array() + 1e-12).all());
            REQUIRE(r.barriers[0].value == c.value);
            const double size = std::abs(c.drift) + c.gain.cwiseAbs().sum() + 1e-12;
            // A linearised barrier reports its exact condition at the applied input (Barrier::exact),
            // the others their row.
            const std::unique_ptr<Barrier> same = b.binding(v, BarrierSoftness{soft, 10.0});
            const RelativeMotion motion = v.vehicle->relative_motion(fb);
            const BarrierContext context{fb, motion, *v.vehicle, &box, &u_nom};
            const double expected = same->linearised() ? same->exact(context, r.u).residual : c.at(r.u);
            REQUIRE(r.barriers[0].residual == Approx(expected).epsilon(1e-9).margin(1e-12 * size));
            if (soft) {
              REQUIRE(r.barriers[0].slack == Approx(std::max(0.0, -r.barriers[0].residual)).margin(1e-15));
            } else {
              REQUIRE(r.barriers[0].slack == 0.0);
              if (r.status != FilterStatus::infeasible) REQUIRE(r.barriers[0].residual >= -1e-8 * size);
            }
            changed += r.u != u_nom ? 1 : 0;
          }
          INFO("samples where the filter changed the input: " << changed);
        }
      }
    }
  }
}
