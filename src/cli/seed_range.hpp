#pragma once
// "--seeds A-B" (inclusive) or "--seeds N".

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace obs_track::cli {

std::optional<std::vector<std::uint64_t>> parse_seed_range(const std::string& text);

}  // namespace obs_track::cli
