#include "obs_track/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>

namespace obs_track::io {
namespace {

namespace fs = std::filesystem;

// Runs of a sweep may write into one directory at once, from threads or processes: a 64-bit
// random part in the temporary's name keeps them apart without any shared state.
std::string random_suffix() {
  std::random_device device;
  const std::uint64_t value = (std::uint64_t{device()} << 32) ^ std::uint64_t{device()};
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

fs::path temporary_beside(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + "." + random_suffix() + ".tmp");
}

[[noreturn]] void fail(const std::string& name, const std::string& why) {
  throw WriteError("cannot write '" + name + "': " + why);
}

std::string reason(int error) { return std::strerror(error); }

// Writes all of `contents`, retrying short writes and interrupted calls.
void write_all(int fd, std::string_view contents, const std::string& name) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(name, "write failed (" + reason(errno) + ")");
    if (n == 0) fail(name, "write failed (no progress)");
    done += static_cast<std::size_t>(n);
  }
}

void sync(int fd, const std::string& name) {
  // A full disk may only show at the flush.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail(name, "flush failed (" + reason(errno) + ")");
}

}  // namespace

void write_all_synced(int fd, std::string_view contents, const std::string& name) {
  write_all(fd, contents, name);
  sync(fd, name);
}

AtomicFileWriter::AtomicFileWriter(const fs::path& path) : path_(path) {
  const std::string name = path.string();
  if (path.filename().empty()) fail(name, "not a file name");
  std::error_code error;
  const fs::file_status existing = fs::status(path, error);  // a link to a regular file is fine
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    fail(name, "it exists and is not a regular file (only regular files are replaced)");
  temporary_ = temporary_beside(path);
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) fail(name, "cannot create '" + temporary_.string() + "' (" + reason(errno) + ")");
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFileWriter::write(std::string_view contents) { write_all(fd_, contents, path_.string()); }

void AtomicFileWriter::commit() {
  const std::string name = path_.string();
  sync(fd_, name);
  // close(2) can report a deferred write error (NFS, some full disks): it counts as one.
  const int result = ::close(fd_);
  fd_ = -1;
  if (result != 0) fail(name, "close failed (" + reason(errno) + ")");
  std::error_code error;
  fs::rename(temporary_, path_, error);  // atomic replacement on POSIX file systems
  if (error) fail(name, "cannot rename '" + temporary_.string() + "' over it (" + error.message() + ")");
  committed_ = true;
}

void write_file_atomic(const fs::path& path, std::string_view contents) {
  AtomicFileWriter file(path);
  file.write(contents);
  file.commit();
}

}  // namespace obs_track::io
