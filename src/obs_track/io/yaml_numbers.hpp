#pragma once
// Numbers and booleans in scenario files, read strictly. yaml-cpp's own conversions go through
// iostreams: they take "010" as octal and "0x10" as hex for integers and report every failure
// as "bad conversion". Here a number is a plain scalar whose whole text is a decimal literal,
// plus YAML's spellings of infinity and NaN (so those can be rejected with a precise message).

#include <optional>
#include <string_view>

namespace obs_track::io {

// The value of a real literal: "0.2", "-3", "1e-9", "+.5", ".inf", "-.Inf", ".nan", ...
// Infinite or NaN results are returned as such; the caller decides whether they are allowed.
// A literal too large for a double gives an infinity; one too small, zero or a subnormal.
std::optional<double> parse_real(std::string_view text);

// The value of a YAML 1.2 boolean: true, True, TRUE, false, False, FALSE. YAML 1.1's yes, no,
// on, off, y and n (which yaml-cpp also takes) are not booleans here.
std::optional<bool> parse_boolean(std::string_view text);

// True when `text` is an optional sign followed by decimal digits only.
bool is_integer_literal(std::string_view text);

// The value of an integer literal if it fits in Int (int, long or std::uint64_t).
template <class Int>
std::optional<Int> parse_integer(std::string_view text);

}  // namespace obs_track::io
