#include "obs_track/io/yaml_numbers.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

namespace obs_track::io {
namespace {

// YAML 1.2 core schema: .inf .Inf .INF with an optional sign, .nan .NaN .NAN without one.
std::optional<double> parse_special_real(std::string_view text) {
  double sign = 1.0;
  std::string_view rest = text;
  if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) {
    sign = rest.front() == '-' ? -1.0 : 1.0;
    rest.remove_prefix(1);
  }
  for (std::string_view inf : {".inf", ".Inf", ".INF"})
    if (rest == inf) return sign * std::numeric_limits<double>::infinity();
  if (rest.size() == text.size())
    for (std::string_view nan : {".nan", ".NaN", ".NAN"})
      if (rest == nan) return std::numeric_limits<double>::quiet_NaN();
  return std::nullopt;
}

// std::from_chars takes '-' but not '+'; drop one '+', and refuse "+-1".
std::optional<std::string_view> without_plus(std::string_view text) {
  if (text.empty() || text.front() != '+') return text;
  text.remove_prefix(1);
  if (text.empty() || text.front() == '+' || text.front() == '-') return std::nullopt;
  return text;
}

}  // namespace

std::optional<double> parse_real(std::string_view text) {
  if (auto special = parse_special_real(text)) return special;
  const auto digits = without_plus(text);
  if (!digits || digits->empty()) return std::nullopt;
  double value = 0.0;
  const char* end = digits->data() + digits->size();
  const auto [stop, error] = std::from_chars(digits->data(), end, value, std::chars_format::general);
  if (stop != end) return std::nullopt;
  if (error == std::errc::result_out_of_range) {
    // from_chars leaves `value` untouched here; strtod tells overflow (inf) from underflow (0).
    return std::strtod(std::string(*digits).c_str(), nullptr);
  }
  if (error != std::errc{}) return std::nullopt;
  return value;
}

std::optional<bool> parse_boolean(std::string_view text) {
  for (std::string_view spelling : {"true", "True", "TRUE"})
    if (text == spelling) return true;
  for (std::string_view spelling : {"false", "False", "FALSE"})
    if (text == spelling) return false;
  return std::nullopt;
}

bool is_integer_literal(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (text.empty()) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

template <class Int>
std::optional<Int> parse_integer(std::string_view text) {
  if (!is_integer_literal(text)) return std::nullopt;
  const auto digits = without_plus(text);
  if (!digits) return std::nullopt;
  Int value{};
  const char* end = digits->data() + digits->size();
  const auto [stop, error] = std::from_chars(digits->data(), end, value, 10);
  if (error != std::errc{} || stop != end) return std::nullopt;
  return value;
}

template std::optional<int> parse_integer<int>(std::string_view);
template std::optional<long> parse_integer<long>(std::string_view);
template std::optional<std::uint64_t> parse_integer<std::uint64_t>(std::string_view);

}  // namespace obs_track::io
