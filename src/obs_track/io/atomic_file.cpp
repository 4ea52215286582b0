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
  throw std::runtime_error("cannot write '" + name + "': " + why);
}

std::string reason(int error) { return std::strerror(error); }

// Closes the descriptor and removes the temporary unless released: every failure path cleans up.
class Temporary {
 public:
  Temporary(fs::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  ~Temporary() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) {
      std::error_code ignored;
      fs::remove(path_, ignored);
    }
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  int fd() const { return fd_; }
  // close(2) can report a deferred write error (NFS, some full disks): it counts as one.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }
  void release() { released_ = true; }

 private:
  fs::path path_;
  int fd_;
  bool released_ = false;
};

}  // namespace

void write_all_synced(int fd, std::string_view contents, const std::string& name) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(name, "write failed (" + reason(errno) + ")");
    if (n == 0) fail(name, "write failed (no progress)");
    done += static_cast<std::size_t>(n);
  }
  // A full disk may only show at the flush.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail(name, "flush failed (" + reason(errno) + ")");
}

void write_file_atomic(const fs::path& path, std::string_view contents) {
  const std::string name = path.string();
  if (path.filename().empty()) fail(name, "not a file name");
  std::error_code error;
  const fs::file_status existing = fs::status(path, error);  // a link to a regular file is fine
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    fail(name, "it exists and is not a regular file (only regular files are replaced)");

  const fs::path temporary = temporary_beside(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(name, "cannot create '" + temporary.string() + "' (" + reason(errno) + ")");
  Temporary file(temporary, fd);
  write_all_synced(file.fd(), contents, name);
  if (const int e = file.close(); e != 0) fail(name, "close failed (" + reason(e) + ")");
  fs::rename(temporary, path, error);  // atomic replacement on POSIX file systems
  if (error) fail(name, "cannot rename '" + temporary.string() + "' over it (" + error.message() + ")");
  file.release();
}

}  // namespace obs_track::io
