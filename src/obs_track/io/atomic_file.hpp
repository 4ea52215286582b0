#pragma once
// Writing an output file so that a reader never sees it half-written: a crash, a full disk or
// a sweep killed midway leaves either the old file or the new one, never a truncated mix.

#include <filesystem>
#include <string_view>

namespace obs_track::io {

// Writes `contents` to a temporary file beside `path` (".NAME.<16 hex digits>.tmp", in the same
// directory so the rename cannot cross file systems), flushes and checks it, then renames it
// over `path`. Throws std::runtime_error naming `path` on failure; the temporary is removed.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

}  // namespace obs_track::io
