#pragma once
// A field or line of a file quoted in a message, never more than an excerpt of it: a reader's
// refusal names what it read, but a line of megabytes (a file with no line ends, a field padded
// by a fuzzer or a broken export) must not be echoed whole into a one-line error.

#include <cstddef>
#include <string>
#include <string_view>

namespace obs_track {

inline constexpr std::size_t kQuotedExcerptChars = 40;

// `text` with each control character (a CR, a newline, a tab, a NUL, DEL) shown as its escape
// (\r, \n, \t, \x00), so that a message quoting it stays one line.
inline std::string escape_control(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\r') out += "\\r";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (byte < 0x20 || byte == 0x7f) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

// The first `shown` characters of `text`, escaped (escape_control), then "..." when it is longer.
inline std::string text_excerpt(std::string_view text, std::size_t shown = kQuotedExcerptChars) {
  const std::string out = escape_control(text.substr(0, shown));
  return text.size() <= shown ? out : out + "...";
}

// 'text', or 'first 40 characters...' (N characters) when it is longer, escaped as text_excerpt.
inline std::string quoted_excerpt(std::string_view text, std::size_t shown = kQuotedExcerptChars) {
  std::string quoted(1, '\'');  // appended to, not "'" + ...: GCC 12 warns falsely (-Wrestrict) on that form
  quoted += text_excerpt(text, shown);
  quoted += '\'';
  return text.size() <= shown ? quoted : quoted + " (" + std::to_string(text.size()) + " characters)";
}

}  // namespace obs_track
