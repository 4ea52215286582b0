// Heap allocations per control step of the CBF filter: the several-barrier QP solver
// must allocate nothing (its workspaces are fixed-size), whatever the active set or the
// fallback, and neither must the filter around it after its first step (filter_into with a
// result kept from step to step, as the closed loop does). Counted
// by interposing malloc in this test program (every operator new and every Eigen allocation
// goes through it); not under AddressSanitizer, which owns malloc itself.

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "obs_track/control/barriers/covariance_barrier.hpp"
#include "obs_track/control/barriers/det_op_barrier.hpp"
#include "obs_track/control/barriers/inverse_condition_barrier.hpp"
#include "obs_track/control/barriers/min_range_barrier.hpp"
#include "obs_track/control/cbf_filter.hpp"
#include "obs_track/math/small_qp.hpp"
#include "test_support.hpp"
#include "vehicle_fixture.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define OBS_TRACK_NO_MALLOC_COUNT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define OBS_TRACK_NO_MALLOC_COUNT 1
#endif
#endif

namespace {
thread_local long allocations = 0;
}

#ifndef OBS_TRACK_NO_MALLOC_COUNT
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  ++allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  ++allocations;
  return __libc_realloc(p, n);
}
}
#endif

using namespace obs_track;

namespace {

// Allocations made by f().
template <class F>
long count_allocations(F&& f) {
  const long before = allocations;
  f();
  return allocations - before;
}

BarrierList four_barriers() {
  BarrierList list;
  // The unicycle's EKF at its defaults (its registered fixture's).
  const Estimator& estimator = *test::registered_vehicle_fixture("unicycle").estimator;
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.0, BarrierSoftness{false, 1e4}));
  list.push_back(std::make_unique<InverseConditionBarrier>(0.1, 0.1, BarrierSoftness{false, 1e4}));
  list.push_back(std::make_unique<CovarianceBarrier>(estimator.covariance_model(0.2), 0.004, 2.0, BarrierSoftness{true, 1e4}));
  list.push_back(std::make_unique<MinRangeBarrier>(0.3, 0.03, 1.0, BarrierSoftness{false, 1e4}, 2.0));
  return list;
}

}  // namespace

TEST_CASE("the small QP allocates nothing, infeasible problems and the fallback included", "[small_qp][allocations]") {
#ifdef OBS_TRACK_NO_MALLOC_COUNT
  WARN("malloc is not counted under a sanitizer: the Release suite counts it");
  return;
#endif
  REQUIRE(count_allocations([] { void* p = std::malloc(16); std::free(p); }) == 1);  // the counter counts
  test::RandomPoints rng(4);
  int infeasible = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SmallQp qp;
    const int nb = 4, nu = 2, ns = trial % 5;  // up to four slacks
    qp.weights.setOnes(nu + ns);
    qp.target.setZero(nu + ns);
    qp.target.head(nu) = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1));
    qp.G.setZero(nb + 2 * nu, nu + ns);
    qp.h.setZero(nb + 2 * nu);
    for (int j = 0; j < nb; ++j) {
      qp.G(j, 0) = rng.uniform(-1, 1);
      qp.G(j, 1) = rng.uniform(-1, 1);
      qp.h[j] = rng.uniform(-0.5, 1.0);
      if (j < ns) {
        qp.G(j, nu + j) = 1.0;
        qp.weights[nu + j] = 1e6;
      }
    }
    for (int i = 0; i < nu; ++i) {
      qp.G(nb + 2 * i, i) = 1.0;
      qp.h[nb + 2 * i] = -0.5;
      qp.G(nb + 2 * i + 1, i) = -1.0;
      qp.h[nb + 2 * i + 1] = -0.5;
    }
    SmallQpSolution s;
    REQUIRE(count_allocations([&] { s = solve(qp); }) == 0);
    infeasible += s.feasible ? 0 : 1;
  }
  CHECK(infeasible > 20);
}

namespace {

// The filter stepped over random unicycle states 1-4 m around the target, with random target
// motion and nominal inputs (covariance_scale(rng) the EKF covariance's diagonal): allocations
// and time per call, after the first (where the workspaces and the result's storage grow).
struct FilterSteps {
  long total = 0, worst = 0;
  int calls = 0, active = 0, infeasible = 0;
  double seconds = 0.0;
};

template <class CovarianceScale>
FilterSteps step_filter(CbfFilter& filter, const InputBox& box, test::RandomPoints& rng, CovarianceScale covariance_scale) {
  FilterSteps out;
  FilterResult r;  // kept from step to step, as the closed loop keeps it
  for (int trial = 0; trial < 2000; ++trial) {
    Feedback fb;
    fb.state = Eigen::Vector4d(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-0.3, 0.3));
    fb.target.position.setZero();
    fb.target.velocity = Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    fb.target.acceleration = Eigen::Vector2d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01));
    fb.covariance = Eigen::Matrix4d::Identity() * covariance_scale(rng);
    const Eigen::VectorXd u_nom = Eigen::Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.785, 0.785));
    const auto t0 = std::chrono::steady_clock::now();
    const long n = count_allocations([&] { filter.filter_into(fb, box, u_nom, r); });
    out.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (trial == 0) continue;
    out.total += n;
    out.worst = std::max(out.worst, n);
    ++out.calls;
    out.infeasible += r.status == FilterStatus::infeasible ? 1 : 0;
    out.active += r.status == FilterStatus::active ? 1 : 0;
  }
  return out;
}

void print_steps(const char* what, const FilterSteps& s) {
  std::printf("%s: %.1f allocations per call (worst %ld), %.2f us per call; %d active, %d infeasible of %d\n", what,
              static_cast<double>(s.total) / s.calls, s.worst, 1e6 * s.seconds / s.calls, s.active, s.infeasible, s.calls);
}

}  // namespace

TEST_CASE("the four-barrier filter's allocations and time per step", "[barriers][filter][allocations]") {
#ifdef OBS_TRACK_NO_MALLOC_COUNT
  WARN("malloc is not counted under a sanitizer: the Release suite counts it");
  return;
#endif
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  CbfFilter filter(four_barriers(), vehicle);
  const InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  test::RandomPoints rng(8);
  const FilterSteps s = step_filter(filter, box, rng, [](test::RandomPoints& g) { return g.uniform(0.0005, 0.003); });
  print_steps("four-barrier filter", s);
  CHECK(s.active > 100);
  CHECK(s.infeasible > 20);
  // The relative motion's and the conditions' gains have their storage inside, and the result
  // keeps its own: after the first step, nothing.
  CHECK(s.worst == 0);
}

TEST_CASE("the one-barrier filter (the paper's) allocates nothing per step", "[barriers][filter][allocations]") {
#ifdef OBS_TRACK_NO_MALLOC_COUNT
  WARN("malloc is not counted under a sanitizer: the Release suite counts it");
  return;
#endif
  // Table I's output_cbf: det_op alone, hard, through the one-halfspace breakpoint solver.
  const Vehicle& vehicle = test::fixture_vehicle("unicycle");
  BarrierList list;
  list.push_back(std::make_unique<DetOpBarrier>(0.1, 0.0, BarrierSoftness{false, 1e4}));
  CbfFilter filter(std::move(list), vehicle);
  const InputBox box{Eigen::Vector2d(-0.3, -0.785), Eigen::Vector2d(0.3, 0.785)};
  test::RandomPoints rng(9);
  const FilterSteps s = step_filter(filter, box, rng, [](test::RandomPoints&) { return 0.001; });
  print_steps("one-barrier filter", s);
  CHECK(s.active > 100);
  CHECK(s.worst == 0);
}
