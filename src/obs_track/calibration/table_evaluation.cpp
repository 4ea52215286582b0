#include "obs_track/calibration/table_evaluation.hpp"

#include <limits>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/report/column_stats.hpp"
#include "obs_track/sim/batch.hpp"

namespace obs_track::calibration {

TableEvaluation evaluate_table(const std::vector<std::string>& scenario_paths, const std::vector<std::string>& overrides,
                               const std::vector<std::uint64_t>& seeds, const std::vector<std::string>& columns, int jobs) {
  std::vector<Scenario> scenarios;
  for (const std::string& path : scenario_paths) scenarios.push_back(io::load_scenario(path, overrides));
  std::vector<Scenario> runs;
  runs.reserve(scenarios.size() * seeds.size());
  for (const Scenario& s : scenarios)
    for (std::uint64_t seed : seeds) {
      runs.push_back(s);
      runs.back().noise.seed = seed;
    }
  const std::vector<BatchOutcome> outcomes = run_batch(runs, jobs);

  std::vector<const MetricColumn*> wanted;
  for (const std::string& name : columns)
    for (const MetricColumn& c : metric_columns())
      if (c.name == name) wanted.push_back(&c);

  TableEvaluation out;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    std::vector<std::vector<double>> values(wanted.size());
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const BatchOutcome& r = outcomes[i * seeds.size() + k];
      if (!r.metrics) {
        if (out.runs_failed++ == 0)
          out.first_error = scenario_paths[i] + " seed " + std::to_string(seeds[k]) + ": " + r.error;
        continue;
      }
      for (std::size_t c = 0; c < wanted.size(); ++c) values[c].push_back(wanted[c]->of(*r.metrics));
    }
    auto& row = out.means[scenarios[i].name];
    for (std::size_t c = 0; c < wanted.size(); ++c)
      // The same mean as `obs_track table` prints (report/column_stats.hpp), in seed order.
      row[wanted[c]->name] =
          values[c].empty() ? std::numeric_limits<double>::quiet_NaN() : column_stats(values[c]).mean;
  }
  return out;
}

}  // namespace obs_track::calibration
