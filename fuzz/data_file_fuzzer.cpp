// libFuzzer target over the readers of the data files beside the scenarios: a recorded track, the
// paper's values, a sweep directory's own files (data_file_properties.hpp; scripts/fuzz.sh runs
// it once per reader, named by OBS_TRACK_FUZZ_READER). Any violated property aborts, so
// libFuzzer saves the input as a crash; copy it to tests/fuzz_regressions_data/<reader>/ to make
// it a regression test.

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "data_file_properties.hpp"

namespace {

obs_track::fuzz::DataReader reader() {
  static const obs_track::fuzz::DataReader chosen = [] {
    const char* name = std::getenv("OBS_TRACK_FUZZ_READER");
    const auto r = obs_track::fuzz::data_reader_named(name ? name : "");
    if (!r) {
      std::fprintf(stderr, "data_file_fuzzer: set OBS_TRACK_FUZZ_READER to track, paper or sweep_dir\n");
      std::exit(2);
    }
    return *r;
  }();
  return chosen;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto problem = obs_track::fuzz::check_data_file_properties(reader(), bytes)) {
    std::fprintf(stderr, "data file property violated: %s\n", problem->c_str());
    std::abort();
  }
  return 0;
}
