#pragma once
// Scenario files in and out: the only place, with the files it uses in io/, that knows YAML.
// The schema (version 1) is declared once in scenario/scenario_keys.hpp and beside each part;
// the defaults are scenario/scenario.hpp's (each vehicle has its own: default_scenario). The
// keys are listed with their units, ranges and meanings by `obs_track keys` and in
// configs/unicycle.yaml and configs/glider.yaml, generated from the same declarations.

#include <stdexcept>
#include <string>
#include <vector>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/scenario/scenario_limits.hpp"

namespace obs_track::io {

// Every problem found in a scenario, one line each, already located:
// "FILE:LINE:COL: key.path: what was expected, got ..." (or "--set ARG: ..." for an override).
// what() is the lines joined by '\n'.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

// Parses the file at `path`, applies `overrides` ("key.path=value", the value in YAML, later
// ones winning), checks everything and fills in the defaults. Throws ScenarioError listing
// all the problems found. The result's source_path is `path`; its name defaults to the stem.
// Work beyond scenario_limits.hpp is refused unless `limits` is LimitPolicy::lift (--force).
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {},
                       LimitPolicy limits = LimitPolicy::enforce);

// The same checks; returns the problems instead of throwing (empty: the scenario is valid).
std::vector<std::string> validate_scenario(const std::string& path,
                                           const std::vector<std::string>& overrides = {},
                                           LimitPolicy limits = LimitPolicy::enforce);

// The same on text in memory, located as if it were the file `name` (the fuzzer's entry point).
std::vector<std::string> validate_scenario_text(const std::string& text, const std::string& name,
                                                const std::vector<std::string>& overrides = {},
                                                LimitPolicy limits = LimitPolicy::enforce);
// Throws ScenarioError as load_scenario does.
Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides = {},
                            LimitPolicy limits = LimitPolicy::enforce);

// The resolved scenario as YAML with every field of its vehicle written (source_path excepted;
// the other vehicle's fields keep their defaults), so loading it again gives an identical
// Scenario. Doubles have 17 significant digits, which round-trip
// exactly. The text starts with a comment line saying obs_track resolved it.
std::string scenario_to_yaml(const Scenario& scenario);

}  // namespace obs_track::io
