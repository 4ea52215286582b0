#include "seed_range.hpp"

#include "obs_track/io/sweep_file.hpp"

namespace obs_track::cli {

// One reading of a seed range for the command line and the sweep file.
std::optional<std::vector<std::uint64_t>> parse_seed_range(const std::string& text) { return sweep::parse_seeds(text); }

}  // namespace obs_track::cli
