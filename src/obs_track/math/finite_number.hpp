#pragma once
// A number read from text that a file or a person wrote: the whole text one finite double, or
// nothing. std::stod reads "0.5abc" as 0.5 and takes "nan" and "inf"; every reader of a number
// in a data file (a track, the paper's values, a sweep's results) uses this instead.

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

namespace obs_track {

inline std::optional<double> parse_finite(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace obs_track
