#pragma once
// What must hold for ANY input to the scenario loader, checked by the fuzzer on every input and
// by tests/regression/test_fuzz_regressions.cpp on every input the fuzzer ever found a problem with:
//   1. it returns: no crash, no hang, no sanitizer report, no exception but ScenarioError;
//   2. every problem is one line, located at the file ("NAME:...") or at a --set argument;
//   3. a file that validates also loads, and its resolved form (scenario_to_yaml) loads back to
//      the same resolved form, so `obs_track run`'s scenario.yaml reproduces the run.
// The input is the file's text; anything after a NUL byte is a list of NUL-separated --set
// arguments, so the fuzzer reaches the override code too.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "obs_track/io/scenario_loader.hpp"

namespace obs_track::fuzz {

struct FuzzInput {
  std::string text;
  std::vector<std::string> overrides;
};

inline FuzzInput split_input(std::string_view bytes) {
  FuzzInput in;
  const std::size_t nul = bytes.find('\0');
  in.text = std::string(bytes.substr(0, nul));
  if (nul == std::string_view::npos) return in;
  std::string_view rest = bytes.substr(nul + 1);
  while (!rest.empty() && in.overrides.size() < 8) {
    const std::size_t next = rest.find('\0');
    in.overrides.emplace_back(rest.substr(0, next));
    rest = next == std::string_view::npos ? std::string_view() : rest.substr(next + 1);
  }
  return in;
}

// nullopt when every property holds; otherwise what failed.
inline std::optional<std::string> check_scenario_properties(std::string_view bytes) {
  static const std::string kName = "fuzz.yaml";
  const FuzzInput in = split_input(bytes);
  const std::vector<std::string> problems = io::validate_scenario_text(in.text, kName, in.overrides);
  for (const std::string& p : problems) {
    if (p.find('\n') != std::string::npos || p.find('\r') != std::string::npos)
      return "a problem spans several lines: " + p;
    if (p.rfind(kName, 0) != 0 && p.rfind("--set ", 0) != 0) return "a problem is not located: " + p;
  }
  if (!problems.empty()) return std::nullopt;

  Scenario loaded;
  try {
    loaded = io::load_scenario_text(in.text, kName, in.overrides);
  } catch (const io::ScenarioError& e) {
    return std::string("validates but does not load: ") + e.what();
  }
  const std::string resolved = io::scenario_to_yaml(loaded);
  try {
    // The resolved file is read as written; limits were checked on the original already.
    Scenario again = io::load_scenario_text(resolved, kName, {}, LimitPolicy::lift);
    again.source_path = loaded.source_path;  // where it came from, not a setting
    again.source_sha256 = loaded.source_sha256;
    if (io::scenario_to_yaml(again) != resolved) return "the resolved form does not load back to itself:\n" + resolved;
  } catch (const io::ScenarioError& e) {
    return "the resolved form does not load: " + std::string(e.what()) + "\n" + resolved;
  }
  return std::nullopt;
}

}  // namespace obs_track::fuzz
