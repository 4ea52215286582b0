#pragma once
// The paper's published numbers, transcribed into a small CSV beside the scenarios
// (header: scenario,<metric column>...), to print beside ours.

#include <map>
#include <string>

namespace obs_track {

// scenario name -> metric column -> value. Throws std::runtime_error naming file and line.
std::map<std::string, std::map<std::string, double>> read_paper_values(const std::string& path);

}  // namespace obs_track
