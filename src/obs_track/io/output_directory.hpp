#pragma once
// Checking where results will go before any work starts: a run or a table that computes for an
// hour and then finds its directory unwritable has lost that hour.

#include <filesystem>

namespace obs_track::io {

// Creates `directory` (and its parents) if missing, then proves that a file can be created,
// written and removed in it, with write_file_atomic's own calls. Throws std::runtime_error
// naming the directory and the system's reason ("cannot write into 'out': ... (Read-only file
// system)"). A disk that fills up later is still reported by write_file_atomic at that write.
// Returns whether it created the directory, so that a run that then fails can remove it again
// and leave nothing behind.
bool check_output_directory(const std::filesystem::path& directory);

// The same for the directory that will hold `file` (the current directory for a bare name).
bool check_output_file_directory(const std::filesystem::path& file);

}  // namespace obs_track::io
