// libFuzzer target over the sweep-file reader and the planner (scripts/fuzz.sh runs it). Any
// violated property (sweep_properties.hpp) aborts, so libFuzzer saves the input as a crash;
// copy it to tests/fuzz_regressions_sweep/ to make it a regression test.

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "sweep_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto problem = obs_track::fuzz::check_sweep_properties(bytes)) {
    std::fprintf(stderr, "sweep property violated: %s\n", problem->c_str());
    std::abort();
  }
  return 0;
}
