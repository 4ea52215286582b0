#include "obs_track/sweep/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace obs_track::sweep {
namespace {

namespace fs = std::filesystem;

int open_lock_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open lock file '" + path.string() + "': " + std::strerror(errno));
  return fd;
}

std::string holder(const fs::path& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text.empty() ? "" : " (" + text + ")";
}

// "pid 1234 on host": who holds it, for the next one's message.
void record_holder(int fd) {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  const std::string text = "pid " + std::to_string(::getpid()) + " on " + host + "\n";
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd, text.data(), text.size(), 0);
  }
}

bool try_lock(int fd, int mode) { return ::flock(fd, mode | LOCK_NB) == 0; }

}  // namespace

DirectoryLock DirectoryLock::acquire(const fs::path& dir, std::optional<Shard> shard) {
  fs::create_directories(dir);
  DirectoryLock lock;
  const fs::path sweep_path = dir / "sweep.lock";
  lock.sweep_fd_ = open_lock_file(sweep_path);
  if (!try_lock(lock.sweep_fd_, shard ? LOCK_SH : LOCK_EX)) {
    throw LockError(dir.string() + ": in use by another obs_track sweep or collect" + holder(sweep_path) +
                    "; the lock " + sweep_path.string() + " is released when that process ends");
  }
  record_holder(lock.sweep_fd_);  // a shard names itself too: any holder will do for the message
  if (!shard) return lock;
  const fs::path shard_path =
      dir / ("shard-" + std::to_string(shard->index) + "-of-" + std::to_string(shard->count) + ".lock");
  lock.shard_fd_ = open_lock_file(shard_path);
  if (!try_lock(lock.shard_fd_, LOCK_EX)) {
    throw LockError(dir.string() + ": shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) +
                    " is already running" + holder(shard_path) + "; the lock " + shard_path.string() +
                    " is released when that process ends");
  }
  record_holder(lock.shard_fd_);
  return lock;
}

DirectoryLock::DirectoryLock(DirectoryLock&& other) noexcept
    : sweep_fd_(std::exchange(other.sweep_fd_, -1)), shard_fd_(std::exchange(other.shard_fd_, -1)) {}

DirectoryLock::~DirectoryLock() {
  // Closing the descriptor releases the flock.
  if (shard_fd_ >= 0) ::close(shard_fd_);
  if (sweep_fd_ >= 0) ::close(sweep_fd_);
}

}  // namespace obs_track::sweep
