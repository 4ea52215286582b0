// A command's work (scenario/run_work.hpp): every costly inner loop counts, beyond its default
// and at its cap, so that nothing validates and then runs for hours; at the defaults nothing is
// added to a plain sample.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "child_process.hpp"
#include "obs_track/control/barriers/backup_set_barrier_part.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/run_work.hpp"
#include "obs_track/scenario/scenario_limits.hpp"
#include "test_support.hpp"

using namespace obs_track;
using Catch::Matchers::Contains;

namespace {

RunWork work_of(const std::vector<std::string>& sets) {
  return run_work(io::load_scenario_text("schema_version: 1\n", "w.yaml", sets, LimitPolicy::lift));
}

}  // namespace

TEST_CASE("at the defaults a sample is a plain sample, for every vehicle", "[limits]") {
  for (const VehicleKind v : kVehicleKinds) {
    INFO(to_string(v));
    const RunWork w = work_of({"vehicle.type=" + std::string(to_string(v)), "controller.nominal=" +
                                                                                std::string(to_string(default_scenario(v).nominal))});
    if (default_scenario(v).nominal != NominalKind::observability_mpc) {
      CHECK(w.per_sample == 1.0);
      CHECK(w.optimiser.empty());
    }
  }
}

TEST_CASE("every inner loop counts beyond its default, at its cap, and is named", "[limits]") {
  struct Loop {
    std::vector<std::string> sets;
    double extra;  // plain samples a sample, expected
    const char* named;
  };
  const Loop loops[] = {
      {{"integrator.max_steps=1000000"}, 980000 * kIntegratorStepWork, "CVODE steps beyond 20000"},
      {{"filter.type=cbf", "filter.solver.grid=10000"}, (10000 - 48) * kFilterGridPointWork, "filter grid points beyond 48"},
      {{"filter.type=cbf", "filter.solver.max_evaluations=100200"}, 100000 * kFilterGridPointWork,
       "filter polish evaluations beyond 200"},
      // The window beyond the default, up to the run's 1251 samples.
      {{"scores.gramian_window=100000"}, (1251 - 10) * kGramianTermWork, "Gramian window terms beyond 10"},
      {{"filter.type=cbf", "filter.barriers.backup_set.enabled=true", "filter.barriers.backup_set.horizon=600",
        "filter.barriers.backup_set.step=0.06"},
       10000 * BackupSetBarrierPart::kRolloutStepWork, "backup_set's own loop"},
  };
  for (const Loop& loop : loops) {
    INFO(loop.named);
    std::vector<std::string> sets = loop.sets;
    sets.push_back("simulation.duration=250");  // 1251 samples at dt 0.2
    const RunWork w = work_of(sets);
    CHECK(w.samples == 1251);
    CHECK(w.per_sample == Approx(1.0 + loop.extra));
    CHECK_THAT(w.optimiser, Contains(loop.named));
  }
  // A barrier's loop counts only when the barrier is on.
  CHECK(work_of({"filter.type=cbf", "filter.barriers.backup_set.enabled=false", "filter.barriers.backup_set.horizon=600"})
            .per_sample == 1.0);
}

TEST_CASE("a table whose inner loops would run for hours is refused before any run, naming the loop", "[cli][limits]") {
  const std::string err = (std::filesystem::temp_directory_path() / ("obs_track_run_work_" + std::to_string(::getpid()))).string();
  const auto r = obs_track::test::run_cli({"table", obs_track::test::source_path("scenarios/paper/table1/output_cbf.yaml"),
                                           "--seeds", "1-1000", "-o", err + "_out/t.csv", "--set",
                                           "filter.barriers.backup_set.enabled=true", "--set",
                                           "filter.barriers.backup_set.horizon=600", "--set",
                                           "filter.barriers.backup_set.step=0.06"},
                                          err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("backup_set's own loop 2000") && Contains("above the limit"));
  CHECK(!std::filesystem::exists(err + "_out"));
  std::filesystem::remove(err);
}
