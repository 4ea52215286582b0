#pragma once
// What must hold for ANY input to the sweep-file reader and the planner, checked by
// sweep_file_fuzzer on every input and by tests/regression/test_fuzz_regressions.cpp on every input it
// ever found a problem with (tests/fuzz_regressions_sweep/):
//   1. it returns: no crash, no hang, no sanitizer report, no exception but ScenarioError;
//   2. every problem is one line, located at the sweep file ("NAME...") or its base scenario;
//   3. a sweep that plans has run names that are unique, one path component each ("." and
//      ".." and '/' excluded) of at most 255 bytes, and its plan.csv reads back to the same runs.
// The text is read as the file `kSweepPath`, a sweep file in the source tree's scenarios/studies/,
// so that "base: ../paper/table1/output_nocbf.yaml" finds a real scenario.

#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sweep/run_plan.hpp"
#include "obs_track/io/sweep_file.hpp"

namespace obs_track::fuzz {

inline const std::string& sweep_fuzz_path() {
  static const std::string path = std::string(OBS_TRACK_SOURCE_DIR) + "/scenarios/studies/fuzz.yaml";
  return path;
}

// Plans with more grid points than this are not planned here (each point loads a scenario, and
// the fuzzer must stay fast); the spec reader still sees every input.
inline constexpr double kMaxFuzzGridPoints = 64;
inline constexpr double kMaxFuzzRuns = 256;  // each planned run renders and hashes its scenario

inline std::optional<std::string> check_problems(const io::ScenarioError& e, const std::string& base) {
  for (const std::string& p : e.errors()) {
    if (p.find('\n') != std::string::npos || p.find('\r') != std::string::npos)
      return "a problem spans several lines: " + p;
    // A problem is bounded (io/diagnostics: its first 300 characters kept), so a long base path is
    // matched by what of it the problem keeps.
    if (p.rfind(sweep_fuzz_path(), 0) != 0 && (base.empty() || p.rfind(base.substr(0, 250), 0) != 0) &&
        p.rfind("--set ", 0) != 0)
      return "a problem is not located: " + p;
  }
  return std::nullopt;
}

inline std::optional<std::string> check_sweep_properties(std::string_view bytes) {
  const std::string text(bytes);
  sweep::SweepSpec spec;
  try {
    spec = sweep::load_sweep_spec_text(text, sweep_fuzz_path());
  } catch (const io::ScenarioError& e) {
    return check_problems(e, "");
  } catch (const std::exception& e) {
    return std::string("the reader threw something other than ScenarioError: ") + e.what();
  }
  double points = 1;
  for (const sweep::Axis& axis : spec.axes) points *= static_cast<double>(axis.size());
  const double seeds = spec.seeds ? static_cast<double>(spec.seeds->size()) : 1.0;
  if (points > kMaxFuzzGridPoints || points * seeds > kMaxFuzzRuns) return std::nullopt;
  sweep::SweepPlan plan;
  try {
    plan = sweep::plan_sweep(spec, {});
  } catch (const io::ScenarioError& e) {
    return check_problems(e, spec.base_path);
  } catch (const std::exception& e) {
    return std::string("the planner threw something other than ScenarioError: ") + e.what();
  }
  std::set<std::string> names;
  for (const sweep::PlannedRun& r : plan.runs) {
    if (r.name.empty() || r.name.size() > 255 || r.name == "." || r.name == ".." ||
        r.name.find('/') != std::string::npos || r.name.find('\0') != std::string::npos)
      return "a run name is not one path component of at most 255 bytes: " + r.name;
    if (!names.insert(r.name).second) return "two runs share the name " + r.name;
  }
  try {
    const sweep::SweepPlan back = sweep::parse_plan_csv(sweep::plan_csv(plan));
    if (back.runs.size() != plan.runs.size() || back.keys != plan.keys) return "plan.csv does not read back";
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
      const sweep::PlannedRun &a = plan.runs[i], &b = back.runs[i];
      if (a.name != b.name || a.seed != b.seed || a.scenario_hash != b.scenario_hash || a.group != b.group ||
          back.group_values[b.group] != plan.group_values[a.group])
        return "plan.csv reads back a different run " + std::to_string(i);
    }
  } catch (const std::exception& e) {
    return std::string("plan.csv does not read back: ") + e.what();
  }
  return std::nullopt;
}

}  // namespace obs_track::fuzz
