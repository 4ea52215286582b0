#include "obs_track/io/output_directory.hpp"

#include <stdexcept>
#include <string>
#include <system_error>

#include "obs_track/io/atomic_file.hpp"

namespace obs_track::io {

namespace fs = std::filesystem;

CreatedDirectories check_output_directory(const fs::path& directory) {
  const fs::path dir = directory.empty() ? fs::path(".") : directory;
  // The directories this call creates, deepest first, so that a command that fails later can
  // remove exactly those (and only while they are empty).
  CreatedDirectories created;
  std::error_code error;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, error)); p = p.parent_path()) {
    created.paths.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, error);
  if (error) {
    remove_created(created);
    throw std::runtime_error("cannot write into '" + dir.string() + "': " + error.message());
  }
  if (!fs::is_directory(dir, error)) throw std::runtime_error("cannot write into '" + dir.string() + "': not a directory");
  // A probe through the real writer: permissions, a read-only mount or a full disk (no room for
  // even one block) all show here, with the same message they would have at the end.
  const fs::path probe = dir / ".obs_track_write_probe";
  try {
    write_file_atomic(probe, "obs_track checks that it can write here before it starts\n");
  } catch (const std::exception& e) {
    remove_created(created);
    throw std::runtime_error("cannot write into '" + dir.string() + "': " + e.what());
  }
  fs::remove(probe, error);
  return created;
}

CreatedDirectories check_output_file_directory(const fs::path& file) {
  std::error_code error;
  const fs::file_status existing = fs::status(file, error);
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    throw std::runtime_error("cannot write '" + file.string() + "': it exists and is not a regular file");
  return check_output_directory(file.parent_path());
}

void remove_created(const CreatedDirectories& created) {
  for (const fs::path& p : created.paths) {
    std::error_code ignored;
    fs::remove(p, ignored);  // removes only an empty directory: anything put there stays
  }
}

}  // namespace obs_track::io
