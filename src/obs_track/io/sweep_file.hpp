#pragma once
// The sweep file's format and its reader, here in io/ with the other files' readers (the one
// place that knows YAML); sweep/ plans and runs what it describes. A sweep file: a base scenario, fixed settings, and the axes along which runs vary (any
// scenario key as a list of values, zipped or crossed, and the seeds as a range). Parsing only
// checks the sweep file's own structure; whether each value suits its scenario key is checked
// by the scenario loader when the plan is made (sweep/run_plan.hpp), so every key is sweepable with
// the scenario's own validation.
//
//   sweep_version: 1
//   base: ../paper/table1/output_nocbf.yaml   # relative to the sweep file
//   seeds: 1-50                               # N or A-B; optional
//   seed_mode: common                         # common (default) or per_run
//   timeseries: false                         # write each run's timeseries.csv (default true)
//   set: {simulation.duration: 100}           # fixed values for every run
//   axes:                                     # crossed in order, the last varying fastest
//     - noise.range_std: [0.1, 0.2, 0.4]
//     - zip: {filter.type: [none, cbf], filter.gamma: [0.1, 0.2]}   # varied together

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace obs_track::sweep {

// How each run's noise seed follows from its values (run_plan.hpp, derive_run_seed).
enum class SeedMode {
  common,   // the replicate's seed for every grid point: paired comparisons (common random numbers)
  per_run,  // mixed with the run's other values: independent noise at every grid point
};
const char* to_string(SeedMode mode);

// One value as its YAML text (what `--set key=TEXT` would take) and where it was written
// ("FILE:LINE:COL"), so a value the scenario loader rejects is reported at its place.
struct ValueText {
  std::string text;
  std::string location;
};

// One scenario key ("noise.range_std") and its values.
struct KeyValues {
  std::string key;
  std::vector<ValueText> values;
};

// One axis: one key, or several zipped keys with equally many values (value i of each together).
struct Axis {
  std::vector<KeyValues> keys;
  std::size_t size() const { return keys.empty() ? 0 : keys.front().values.size(); }
};

struct Setting {
  std::string key;
  ValueText value;
};

struct SweepSpec {
  std::string path;       // the sweep file as given
  std::string name;       // default: the file's stem
  std::string base_path;  // the base scenario, resolved against the sweep file's directory
  std::vector<Setting> settings;
  std::vector<Axis> axes;
  std::optional<std::vector<std::uint64_t>> seeds;
  SeedMode seed_mode = SeedMode::common;
  bool timeseries = true;
};

// Reads and checks a sweep file. Throws io::ScenarioError with every problem, one located
// line each ("FILE:LINE:COL: axes[1]: ...").
// The file must be a regular file of at most io::kMaxInputFileBytes (io/input_file.hpp).
SweepSpec load_sweep_spec(const std::string& path);

// The same for the text of a sweep file known as `path` (base is resolved against its
// directory): for the fuzzer and the tests.
SweepSpec load_sweep_spec_text(const std::string& text, const std::string& path);

// The most seeds one range may list (a sweep file's seeds, table's --seeds).
inline constexpr std::uint64_t kMaxSeeds = 1000000;

// "N" or "A-B" (inclusive, A <= B, at most kMaxSeeds seeds, any uint64 values up to
// 2^64 - 1); nullopt when malformed, negative or out of range.
std::optional<std::vector<std::uint64_t>> parse_seeds(const std::string& text);

}  // namespace obs_track::sweep
