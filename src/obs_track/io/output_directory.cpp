#include "obs_track/io/output_directory.hpp"

#include <stdexcept>
#include <string>
#include <system_error>

#include "obs_track/io/atomic_file.hpp"

namespace obs_track::io {

namespace fs = std::filesystem;

bool check_output_directory(const fs::path& directory) {
  const fs::path dir = directory.empty() ? fs::path(".") : directory;
  std::error_code error;
  const bool created = fs::create_directories(dir, error);
  if (error) throw std::runtime_error("cannot write into '" + dir.string() + "': " + error.message());
  if (!fs::is_directory(dir, error)) throw std::runtime_error("cannot write into '" + dir.string() + "': not a directory");
  // A probe through the real writer: permissions, a read-only mount or a full disk (no room for
  // even one block) all show here, with the same message they would have at the end.
  const fs::path probe = dir / ".obs_track_write_probe";
  try {
    write_file_atomic(probe, "obs_track checks that it can write here before it starts\n");
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write into '" + dir.string() + "': " + e.what());
  }
  fs::remove(probe, error);
  return created;
}

bool check_output_file_directory(const fs::path& file) {
  std::error_code error;
  const fs::file_status existing = fs::status(file, error);
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    throw std::runtime_error("cannot write '" + file.string() + "': it exists and is not a regular file");
  return check_output_directory(file.parent_path());
}

}  // namespace obs_track::io
