#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: what `sha256sum` prints.
// The resolved scenario names every file a run read by this hash (a recorded track, the
// scenario file itself), so a record can be checked against the files with standard tools, and
// a rerun of the record refuses a file whose content has changed since.

#include <string>
#include <string_view>

namespace obs_track {

std::string sha256_hex(std::string_view bytes);

// Whether `text` has the form sha256_hex gives (64 lowercase hex digits).
bool is_sha256_hex(std::string_view text);

}  // namespace obs_track
