// The observability MPC's method fast against the reference at the same states: at every sample
// of recorded closed-loop runs (unicycle and glider, Table III's scenarios, seeds 1 and 3), the fast
// method's cost is no worse than the reference's (support/mpc_method_comparison.hpp states the
// tolerance), and a crippled method (three evaluations per sample) is caught.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "obs_track/io/scenario_loader.hpp"
#include "mpc_method_comparison.hpp"
#include "test_support.hpp"

using namespace obs_track;

namespace {

Scenario table3(const std::string& stem, double duration, std::uint64_t seed, ObservabilityMpcMethod method) {
  Scenario sc = io::load_scenario(test::source_path("scenarios/paper/table3/" + stem + ".yaml"));
  sc.simulation.duration = duration;
  sc.noise.seed = seed;
  sc.nominals.of<ObservabilityMpcParams>().method = method;
  return sc;
}

std::vector<test::MethodStep> compare(const Scenario& sc, const ObservabilityMpcParams& candidate) {
  const RunRecord run = run_closed_loop(sc);
  const std::vector<test::RecordedSample> samples = test::recorded_samples(sc, run);
  return sc.vehicle == VehicleKind::glider ? test::compare_glider(sc, samples, candidate)
                                           : test::compare_unicycle(sc, samples, candidate);
}

int count_worse(const std::vector<test::MethodStep>& steps) {
  int worse = 0;
  for (const test::MethodStep& s : steps) worse += !test::no_worse(s);
  return worse;
}

double mean_evaluations(const std::vector<test::MethodStep>& steps, bool candidate) {
  double sum = 0.0;
  for (const test::MethodStep& s : steps) sum += candidate ? s.candidate_evaluations : s.reference_evaluations;
  return sum / static_cast<double>(steps.size());
}

void check_method(const std::string& stem, double duration, std::uint64_t seed = 1) {
  const Scenario sc = table3(stem, duration, seed, ObservabilityMpcMethod::reference);
  const std::vector<test::MethodStep> steps =
      compare(sc, test::with_method(sc.nominals.of<ObservabilityMpcParams>(), ObservabilityMpcMethod::fast));
  // The rebuilt feedback is the loop's: the reference reproduces the run's inputs bit for bit.
  for (const test::MethodStep& s : steps) REQUIRE(s.reproduces_run);
  INFO(stem << ": evaluations per sample, reference " << mean_evaluations(steps, false) << ", fast "
            << mean_evaluations(steps, true));
  CHECK(count_worse(steps) == 0);
  // The test can fail: three evaluations per sample end short of the reference's optimum.
  ObservabilityMpcParams crippled = test::with_method(sc.nominals.of<ObservabilityMpcParams>(), ObservabilityMpcMethod::fast);
  crippled.max_evaluations = 3;
  CHECK(count_worse(compare(sc, crippled)) > 0);
}

}  // namespace

TEST_CASE("observability MPC, method fast: no worse than the reference at every sample of a unicycle run",
          "[observability_mpc][mpc_methods]") {
  check_method("unicycle_optimize", 40.0);
}

// Seed 3's first 40 s hold sample 155 (t = 31 s), where the scaled solve alone ended at the other
// of a near-mirror pair of minima, 8.8e-4 above the reference's; the mirrored probe finds it.
TEST_CASE("observability MPC, method fast: no worse than the reference where the scaled solve alone was (seed 3)",
          "[observability_mpc][mpc_methods]") {
  check_method("unicycle_optimize", 40.0, 3);
}

TEST_CASE("observability MPC, method fast: no worse than the reference at every sample of a glider run",
          "[glider][observability_mpc][mpc_methods]") {
  check_method("glider_optimize", 20.0);
}

// The study behind docs/results/observability-mpc.md (hidden: whole Table III runs, ~10 s per
// seed and vehicle): OBS_TRACK_MPC_SEEDS=A-B (default 1-1) seeds of both optimize scenarios at
// full length, one CSV row per sample to OBS_TRACK_MPC_CSV (default mpc_methods.csv).
TEST_CASE("observability MPC methods at every sample of whole Table III runs (study)", "[.mpc_methods_study]") {
  const char* seeds_env = std::getenv("OBS_TRACK_MPC_SEEDS");
  const char* csv_env = std::getenv("OBS_TRACK_MPC_CSV");
  int first = 1, last = 1;
  if (seeds_env && std::sscanf(seeds_env, "%d-%d", &first, &last) < 2) last = first;
  std::FILE* out = std::fopen(csv_env ? csv_env : "mpc_methods.csv", "w");
  REQUIRE(out);
  std::fprintf(out, "scenario,seed,driven_by,sample,reference_cost,candidate_cost,reference_evaluations,candidate_evaluations\n");
  for (const char* stem : {"unicycle_optimize", "glider_optimize"}) {
    for (int seed = first; seed <= last; ++seed) {
      // The states of a run of each method: the reference's own and the candidate's.
      for (ObservabilityMpcMethod driver : kObservabilityMpcMethods) {
        Scenario sc = io::load_scenario(test::source_path(std::string("scenarios/paper/table3/") + stem + ".yaml"));
        sc.noise.seed = static_cast<std::uint64_t>(seed);
        sc.nominals.of<ObservabilityMpcParams>().method = driver;
        const std::vector<test::MethodStep> steps =
            compare(sc, test::with_method(sc.nominals.of<ObservabilityMpcParams>(), ObservabilityMpcMethod::fast));
        for (std::size_t k = 0; k < steps.size(); ++k) {
          const test::MethodStep& s = steps[k];
          std::fprintf(out, "%s,%d,%s,%zu,%.17g,%.17g,%d,%d\n", stem, seed, to_string(driver), k, s.reference, s.candidate,
                       s.reference_evaluations, s.candidate_evaluations);
        }
        CHECK(count_worse(steps) == 0);
      }
    }
  }
  std::fclose(out);
}
