#pragma once
// The outline of a YAML stream: how many documents, where the second one's root is, and whether
// yaml-cpp's parser got stuck. Needed because YAML::LoadAll in yaml-cpp 0.7 (Debian 12) loops
// forever, allocating gigabytes, on a stream its parser cannot advance through: a ',' where a
// document's content should start (found by our fuzzer; a known parser bug of yaml-cpp, fixed in
// its later releases, not in 0.7). This walks the stream with the parser itself and stops when a
// document starts where the previous one did.

#include <string>

#include <yaml-cpp/yaml.h>

namespace obs_track::io {

struct StreamOutline {
  int documents = 0;                  // counted up to the first one that makes no progress
  bool first_is_null = false;         // the first document's root is null (an empty file)
  YAML::Mark second_root;             // the root of the second document, when there is one
  bool stuck = false;                 // the parser stopped advancing at `stuck_at`
  YAML::Mark stuck_at;
};

// Throws YAML::Exception (with its mark) on a syntax error, as YAML::Load would.
StreamOutline outline_stream(const std::string& text);

}  // namespace obs_track::io
