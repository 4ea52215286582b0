#pragma once
// A field or line of a file quoted in a message, never more than an excerpt of it: a reader's
// refusal names what it read, but a line of megabytes (a file with no line ends, a field padded
// by a fuzzer or a broken export) must not be echoed whole into a one-line error.

#include <cstddef>
#include <string>
#include <string_view>

namespace obs_track {

inline constexpr std::size_t kQuotedExcerptChars = 40;

// 'text', or 'first 40 characters...' (N characters) when it is longer.
inline std::string quoted_excerpt(std::string_view text, std::size_t shown = kQuotedExcerptChars) {
  if (text.size() <= shown) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, shown)) + "...' (" + std::to_string(text.size()) + " characters)";
}

}  // namespace obs_track
