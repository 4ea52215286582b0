#pragma once
// What a YAML parser's exception says to a user, the same for every file the program reads.

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/exceptions.h>

#include <string>

namespace obs_track::io {

// yaml-cpp's guard against deep nesting (its DeepRecursion) reports itself as "bad file"; say
// what it is. Every other parser error keeps yaml-cpp's own words.
inline std::string yaml_syntax_problem(const YAML::Exception& error, const std::string& prefix = "YAML syntax error: ") {
  if (dynamic_cast<const YAML::DeepRecursion*>(&error) != nullptr)
    return "nested too deep (more than " + std::to_string(static_cast<const YAML::DeepRecursion&>(error).depth()) +
           " levels of lists and maps; a scenario needs a handful)";
  return prefix + error.msg;
}

}  // namespace obs_track::io
