// libFuzzer target over the scenario loader and validator (scripts/fuzz.sh runs it). Any
// violated property (scenario_properties.hpp) aborts, so libFuzzer saves the input as a crash;
// copy it to tests/fuzz_regressions/ to make it a regression test.

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "scenario_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto problem = obs_track::fuzz::check_scenario_properties(bytes)) {
    std::fprintf(stderr, "scenario property violated: %s\n", problem->c_str());
    std::abort();
  }
  return 0;
}
