#pragma once
// Runs of the bundled min-range study's scenarios (scenarios/studies/min_range/STEM.yaml), each
// at seeds 1..seeds, in one batch: what the closed-loop tests of the safety barriers check.

#include <cstdint>
#include <string>
#include <vector>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/batch.hpp"
#include "test_support.hpp"

namespace obs_track::test {

struct StudyRuns {
  std::vector<Scenario> runs;
  std::vector<BatchOutcome> outcomes;  // one per run, in order
};

inline StudyRuns min_range_study_runs(const std::vector<std::string>& stems, std::uint64_t seeds) {
  StudyRuns out;
  for (const std::string& stem : stems) {
    const Scenario base = io::load_scenario(source_path("scenarios/studies/min_range/" + stem + ".yaml"));
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      out.runs.push_back(base);
      out.runs.back().noise.seed = seed;
    }
  }
  out.outcomes = run_batch(out.runs, 0);
  return out;
}

}  // namespace obs_track::test
