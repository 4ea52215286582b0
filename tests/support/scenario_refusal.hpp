#pragma once
// What loading a scenario's text refuses: the located lines joined, or "" when it loads.

#include <string>
#include <vector>

#include "obs_track/io/scenario_loader.hpp"

namespace obs_track::test {

inline std::string scenario_refusal(const std::string& text, const std::string& name,
                                    const std::vector<std::string>& overrides = {}) {
  try {
    io::load_scenario_text(text, name, overrides);
  } catch (const io::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace obs_track::test
