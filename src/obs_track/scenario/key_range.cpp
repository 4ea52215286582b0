#include "obs_track/scenario/key_range.hpp"

#include <cstdio>

namespace obs_track {
namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

std::string KeyRange::text() const {
  if (magnitude_bound_only()) {
    // Only a lower bound of its own: "> 0", ">= 0", or none at all.
    if (min == -kMaxMagnitude && !min_open) return "";
    return std::string(min_open ? " > " : " >= ") + number(min);
  }
  return std::string(" in ") + (min_open ? "(" : "[") + number(min) + ", " + number(max) + (max_open ? ")" : "]");
}

}  // namespace obs_track
