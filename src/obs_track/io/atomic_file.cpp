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
#include <utility>
#include <vector>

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
  // Appended in place: GCC 12 warns (-Wrestrict, a false positive) on "." + std::string&&.
  std::string name = ".";
  name += path.filename().string();
  name += '.';
  name += random_suffix();
  name += ".tmp";
  return path.parent_path() / name;
}

[[noreturn]] void fail(const std::string& name, const std::string& why) {
  throw WriteError("cannot write '" + name + "': " + why);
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

namespace {

// Writes all of `contents`, retrying short writes and interrupted calls (no flush).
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

}  // namespace

void write_all_synced(int fd, std::string_view contents, const std::string& name) {
  write_all(fd, contents, name);
  // A full disk may only show at the flush.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail(name, "flush failed (" + reason(errno) + ")");
}

namespace {

void check_replaceable(const fs::path& path) {
  const std::string name = path.string();
  if (path.filename().empty()) fail(name, "not a file name");
  std::error_code error;
  // The name itself, not what a link names: renaming over a link would delete the link, and a
  // link is not a file of ours to replace.
  const fs::file_status existing = fs::symlink_status(path, error);
  if (fs::is_symlink(existing))
    fail(name, "it exists and is a symbolic link (only regular files are replaced; links are never followed or "
               "removed)");
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    fail(name, "it exists and is not a regular file (only regular files are replaced)");
}

// The written, flushed and closed temporary of one file, removed unless renamed into place.
class Staged {
 public:
  Staged(fs::path path, std::string_view contents) : path_(std::move(path)), temporary_(temporary_beside(path_)) {
    const std::string name = path_.string();
    const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) fail(name, "cannot create '" + temporary_.string() + "' (" + reason(errno) + ")");
    Temporary file(temporary_, fd);
    write_all_synced(file.fd(), contents, name);
    if (const int e = file.close(); e != 0) fail(name, "close failed (" + reason(e) + ")");
    file.release();
  }
  Staged(Staged&& other) noexcept
      : path_(std::move(other.path_)), temporary_(std::move(other.temporary_)), done_(std::exchange(other.done_, true)) {}
  Staged(const Staged&) = delete;
  Staged& operator=(const Staged&) = delete;
  ~Staged() {
    if (done_) return;
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
  void commit() {
    check_replaceable(path_);  // again: something may have appeared there meanwhile
    std::error_code error;
    fs::rename(temporary_, path_, error);  // atomic replacement on POSIX file systems
    if (error) fail(path_.string(), "cannot rename '" + temporary_.string() + "' over it (" + error.message() + ")");
    done_ = true;
  }

 private:
  fs::path path_;
  fs::path temporary_;
  bool done_ = false;
};

}  // namespace

void write_file_atomic(const fs::path& path, std::string_view contents) {
  check_replaceable(path);
  Staged staged(path, contents);
  staged.commit();
}

void write_files_atomic(const std::vector<std::pair<fs::path, std::string>>& files,
                        const std::function<void()>& before_renames) {
  for (const auto& [path, contents] : files) check_replaceable(path);
  std::vector<Staged> staged;
  staged.reserve(files.size());
  for (const auto& [path, contents] : files) staged.emplace_back(path, contents);
  // Only renames are left: they do not allocate blocks, so a full disk cannot stop them. The
  // last file marks the set complete: the old one goes before the others are replaced (a kill
  // in between leaves a set without its mark, never an old mark beside new files).
  if (staged.size() > 1) {
    std::error_code ignored;
    if (fs::is_regular_file(fs::symlink_status(files.back().first, ignored))) fs::remove(files.back().first, ignored);
  }
  if (before_renames) before_renames();
  for (Staged& s : staged) s.commit();
}


// The streamed file (a run's timeseries): written as it goes into a temporary beside `path`,
// renamed into place by commit(), removed when destroyed uncommitted.
AtomicFileWriter::AtomicFileWriter(const fs::path& path) : path_(path) {
  check_replaceable(path);
  const std::string name = path.string();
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

void AtomicFileWriter::finish() {
  if (finished_) return;
  const std::string name = path_.string();
  write_all_synced(fd_, std::string_view(), name);  // flushes to the device
  // close(2) can report a deferred write error (NFS, some full disks): it counts as one.
  const int result = ::close(fd_);
  fd_ = -1;
  if (result != 0) fail(name, "close failed (" + reason(errno) + ")");
  finished_ = true;
}

void AtomicFileWriter::commit() {
  finish();
  const std::string name = path_.string();
  check_replaceable(path_);  // again: something may have appeared there meanwhile
  std::error_code error;
  fs::rename(temporary_, path_, error);  // atomic replacement on POSIX file systems
  if (error) fail(name, "cannot rename '" + temporary_.string() + "' over it (" + error.message() + ")");
  committed_ = true;
}

}  // namespace obs_track::io
