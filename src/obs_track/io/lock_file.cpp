#include "obs_track/io/lock_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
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
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open lock file '" + path.string() + "': " + std::strerror(errno));
  LockFile lock(fd, path);
  if (::flock(fd, (mode == Mode::shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) return std::nullopt;
  return lock;
}

LockFile::LockFile(LockFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), path_(std::move(other.path_)), remove_(std::exchange(other.remove_, false)) {}

LockFile::~LockFile() {
  if (fd_ < 0) return;
  if (remove_) ::unlink(path_.c_str());  // while still held: nobody else holds this file now
  ::close(fd_);                          // releases the flock
}

void LockFile::record_holder() const {
  const std::string text = "pid " + std::to_string(::getpid()) + " on " + this_host() + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd_, text.data(), text.size(), 0);
  }
}

std::string live_holder(const fs::path& path) {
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
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);  // NFS emulates flock with write locks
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
