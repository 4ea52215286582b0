#pragma once
// Checking where results will go before any work starts: a run or a table that computes for an
// hour and then finds its directory unwritable has lost that hour.

#include <filesystem>
#include <vector>

namespace obs_track::io {

// The directories a check created (deepest first): a command that then fails with exit 2 or 3
// removes them again with remove_created, leaving nothing behind.
struct CreatedDirectories {
  std::vector<std::filesystem::path> paths;
};

// Creates `directory` (and its parents) if missing, then proves that a file can be created,
// written and removed in it, with write_file_atomic's own calls. Throws std::runtime_error
// naming the directory and the system's reason ("cannot write into 'out': ... (Read-only file
// system)"). A disk that fills up later is still reported by write_file_atomic at that write.
// Returns the directories it created (the leaf and any missing parents).
CreatedDirectories check_output_directory(const std::filesystem::path& directory);

// The same for the directory that will hold `file` (the current directory for a bare name).
CreatedDirectories check_output_file_directory(const std::filesystem::path& file);

// Removes the directories `created` lists that are empty, deepest first.
void remove_created(const CreatedDirectories& created);

// Throws std::runtime_error when an output path names the same file as an input (the scenario,
// a --paper file, a track file): `table s.yaml -o s.yaml` would replace the scenario with its
// table. Compared by identity (fs::equivalent), so another spelling or a hard link is caught.
void refuse_output_onto_input(const std::vector<std::filesystem::path>& outputs,
                              const std::vector<std::filesystem::path>& inputs);

}  // namespace obs_track::io
