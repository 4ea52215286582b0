#include "seed_range.hpp"

#include <charconv>

namespace obs_track::cli {

namespace {

std::optional<std::uint64_t> parse_uint(const std::string& s) {
  std::uint64_t v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<std::vector<std::uint64_t>> parse_seed_range(const std::string& text) {
  const auto dash = text.find('-');
  const auto a = parse_uint(text.substr(0, dash));
  const auto b = dash == std::string::npos ? a : parse_uint(text.substr(dash + 1));
  if (!a || !b || *b < *a || *b - *a >= 1000000) return std::nullopt;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = *a; s <= *b; ++s) seeds.push_back(s);
  return seeds;
}

}  // namespace obs_track::cli
