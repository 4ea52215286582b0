#pragma once
// The keys that parts declare once (targets/ so far), listed for the reference
// (`obs_track keys`, docs/reference/scenario-keys.md): the section, the key, its default as the
// resolved scenario writes it, its unit, range and meaning.

#include <string>
#include <vector>

namespace obs_track::io {

struct DeclaredKey {
  std::string section;  // "target (type: circle)"
  std::string key;      // "target.radius"
  std::string default_text;
  std::string unit;
  std::string range;    // "> 0", ">= 0", "any", "[0, 1]", "true or false", "text", "at least 2 points"
  std::string meaning;
};

std::vector<DeclaredKey> declared_keys();

}  // namespace obs_track::io
