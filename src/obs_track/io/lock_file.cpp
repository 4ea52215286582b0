#include "obs_track/io/lock_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <utility>

namespace obs_track::io {
namespace {

namespace fs = std::filesystem;

std::string this_host() {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  return host;
}

}  // namespace

std::optional<LockFile> LockFile::try_acquire(const fs::path& path, Mode mode) {
  // Never through a link (O_NOFOLLOW: a link planted at the lock's name would have the lock
  // created, written and then deleted elsewhere), never on a FIFO or device (checked on the
  // descriptor, O_NONBLOCK so that opening cannot block).
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (fd < 0) {
    const int error = errno;
    throw std::runtime_error("cannot open lock file '" + path.string() + "': " +
                             (error == ELOOP ? std::string("it is a symbolic link (a lock file is never followed; "
                                                           "remove the link)")
                                             : std::string(std::strerror(error))));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("cannot open lock file '" + path.string() +
                             "': it exists and is not a regular file (only a regular file is used as a lock)");
  }
  LockFile lock(fd, path);
  lock.device_ = st.st_dev;
  lock.inode_ = st.st_ino;
  if (::flock(fd, (mode == Mode::shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) return std::nullopt;
  return lock;
}

LockFile::LockFile(LockFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      remove_(std::exchange(other.remove_, false)),
      device_(other.device_),
      inode_(other.inode_) {}

LockFile::~LockFile() {
  if (fd_ < 0) return;
  // While still held: nobody else holds this file now. Only if the name is still our file: what
  // was put in its place meanwhile (a link, another file) is not ours to delete.
  struct stat st {};
  if (remove_ && ::lstat(path_.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_dev == device_ &&
      st.st_ino == inode_)
    ::unlink(path_.c_str());
  ::close(fd_);  // releases the flock
}

void LockFile::record_holder() const {
  const std::string text = "pid " + std::to_string(::getpid()) + " on " + this_host() + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd_, text.data(), text.size(), 0);
  }
}

std::string live_holder(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(path, error))) return "";  // not ours to read
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  // "pid PID on HOST"
  constexpr std::string_view kPid = "pid ", kOn = " on ";
  if (text.rfind(kPid, 0) != 0) return "";
  const std::size_t on = text.find(kOn);
  if (on == std::string::npos) return "";
  long pid = 0;
  const auto [end, ec] = std::from_chars(text.data() + kPid.size(), text.data() + on, pid);
  if (ec != std::errc() || end != text.data() + on || pid <= 0) return "";
  const std::string host = text.substr(on + kOn.size());
  if (host != this_host()) return " (" + text + ", as recorded)";
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return "";
  return " (" + text + ")";
}

bool lock_is_held(const fs::path& path) {
  // NFS emulates flock with write locks; never through a link, never blocking on a FIFO.
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // drops the probe's lock if it got one
  return held;
}

LockFile lock_output_directory(const fs::path& dir) {
  const fs::path path = (dir.empty() ? fs::path(".") : dir) / ".obs_track.lock";
  std::optional<LockFile> lock = LockFile::try_acquire(path, LockFile::Mode::exclusive);
  if (!lock) {
    throw LockBusy((dir.empty() ? std::string(".") : dir.string()) + ": another obs_track command is writing into it" +
                   live_holder(path) + "; the lock " + path.string() +
                   " is released when that process ends (or use another output directory)");
  }
  lock->record_holder();
  lock->remove_on_release();
  return std::move(*lock);
}

}  // namespace obs_track::io
