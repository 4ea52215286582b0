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
  const fs::file_status existing = fs::symlink_status(file, error);  // the name, not what a link names
  if (fs::is_symlink(existing))
    throw std::runtime_error("cannot write '" + file.string() + "': it exists and is a symbolic link (links are never "
                                                                 "followed or replaced)");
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

void refuse_output_onto_input(const std::vector<fs::path>& outputs, const std::vector<fs::path>& inputs) {
  for (const fs::path& out : outputs) {
    for (const fs::path& in : inputs) {
      std::error_code error;
      if (!in.empty() && fs::exists(out, error) && fs::equivalent(out, in, error) && !error)
        throw std::runtime_error("cannot write '" + out.string() + "': it is the input file '" + in.string() +
                                 "' (an output never replaces an input; choose another output path)");
    }
  }
}

}  // namespace obs_track::io
