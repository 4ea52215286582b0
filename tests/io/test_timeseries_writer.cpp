// The streamed timeseries (io/timeseries_writer.hpp): the file a run writes as it goes holds
// exactly the bytes of io::timeseries_csv over the same run's stored rows, the statistics
// accumulated on the way equal compute_metrics over those rows, and a writer that is not
// committed leaves neither the file nor its temporary.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "obs_track/io/results_csv.hpp"
#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/io/timeseries_writer.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace obs_track;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("obs_track_writer_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a streamed timeseries is the stored run's timeseries, byte for byte", "[io][closed_loop]") {
  // The glider's rows are long: 300 s of them span several of the writer's blocks.
  for (const char* path : {"scenarios/paper/table1/output_cbf.yaml", "scenarios/studies/barriers/covariance_soft_min_range.yaml",
                           "scenarios/paper/table2/output_cbf.yaml"}) {
    INFO(path);
    Scenario sc = io::load_scenario(test::source_path(path));
    sc.simulation.duration = 300.0;
    const fs::path dir = fresh_dir("same");
    RunResult streamed;
    {
      io::TimeseriesWriter writer(dir / "timeseries.csv");
      streamed = run_closed_loop(sc, writer);
      writer.commit();
    }
    const RunRecord stored = run_closed_loop(sc);
    const std::string file = read(dir / "timeseries.csv");
    CHECK(file.size() > 300 * 1024);
    CHECK(file == io::timeseries_csv(stored));
    const RunMetrics m = compute_metrics(stored);
    for (const MetricColumn& c : metric_columns()) {
      if (c.kind == ColumnKind::clock) continue;
      INFO(c.name);
      const double a = c.of(streamed.metrics), b = c.of(m);
      CHECK(((std::isnan(a) && std::isnan(b)) || a == b));
    }
    fs::remove_all(dir);
  }
}

TEST_CASE("a timeseries writer that is not committed leaves nothing behind", "[io]") {
  const fs::path dir = fresh_dir("abandon");
  {
    io::TimeseriesWriter writer(dir / "timeseries.csv");
    writer.begin(RunLabels{});
    SampleRecord s;
    s.target_position.setZero();
    s.true_relative.setZero();
    s.true_relative_velocity.setZero();
    s.estimated_relative.setZero();
    for (int i = 0; i < 5000; ++i) writer.add(s);  // past one block: the temporary has data
  }
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}
