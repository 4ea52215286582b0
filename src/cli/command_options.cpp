// The checks of the numeric options that CLI11 would take too loosely: its integer options
// accept "-1" for an unsigned seed on some versions, and any int for -j.

#include <charconv>
#include <iostream>

#include "commands.hpp"

namespace obs_track::cli {

bool jobs_ok(const char* command, int jobs) {
  if (jobs >= 0 && jobs <= kMaxJobs) return true;
  std::cerr << "obs_track " << command << ": -j " << jobs << ": expected a number of threads from 1 to " << kMaxJobs
            << " (0: all cores)\n";
  return false;
}

bool parse_seed_option(const char* command, const std::string& text, std::uint64_t& seed) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) {
    seed = value;
    return true;
  }
  std::cerr << "obs_track " << command << ": --seed " << text
            << ": expected a whole number from 0 to 18446744073709551615 (2^64 - 1)\n";
  return false;
}

}  // namespace obs_track::cli
