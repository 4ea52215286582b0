#pragma once
// Writing an output file so that a reader never sees it half-written: a crash, a kill -9, a full
// disk or a sweep killed midway leaves either the old file or the new one, never a truncated mix.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace obs_track::io {

// Writes `contents` to a temporary file beside `path` (".NAME.<16 hex digits>.tmp", in the same
// directory so the rename cannot cross file systems), flushes it to the device, then renames it
// over `path`. Throws std::runtime_error naming `path` and the system's reason at the first
// failure (a full disk at the write that fails); the temporary is removed. Refuses to replace
// anything but a regular file (a device such as /dev/full, a directory, a pipe).
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// A set of files that belong together (a table and its markdown; a run's summary with its
// timeseries): all are written and flushed to temporaries first, and only when every one of
// them is complete are they renamed into place, in the order given. The last file marks the set
// complete: an old one is removed before the others are renamed, so a kill among the renames
// leaves a set without its mark, never an old mark beside new files. A failure while writing (a full disk) leaves every old file as it was and
// no temporary. Refuses, before writing anything, if any path is not a regular file.
void write_files_atomic(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// Writes all of `contents` to the open descriptor `fd` and flushes it (fsync), retrying short
// writes. Throws std::runtime_error "cannot write 'NAME': write failed (REASON)" at the first
// failed call. The part of write_file_atomic that meets a full device.
void write_all_synced(int fd, std::string_view contents, const std::string& name);

}  // namespace obs_track::io
