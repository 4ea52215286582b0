#pragma once
// flock(2) lock files that say who holds them. The kernel drops a flock when its holder exits
// or is killed (even by SIGKILL), so there is never a stale lock to clean up; the file stays and
// holds "pid PID on HOST" of its last exclusive holder, for the message of the next one. A
// recorded holder is named only when it is still alive (checked with kill(pid, 0) on this host):
// a dead one is not named, so a message never sends a user after a process that is gone.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace obs_track::io {

class LockBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An open lock file; closing it releases the lock.
class LockFile {
 public:
  enum class Mode { shared, exclusive };
  // Opens (creating) `path` and takes its lock without waiting. Returns nullopt when another
  // process holds it; throws std::runtime_error when the file cannot be opened.
  static std::optional<LockFile> try_acquire(const std::filesystem::path& path, Mode mode);

  LockFile(LockFile&& other) noexcept;
  LockFile& operator=(LockFile&&) = delete;
  LockFile(const LockFile&) = delete;
  ~LockFile();

  // Writes "pid PID on HOST" into the file, for the next one's message.
  void record_holder() const;

  // Removes the file when the lock is released (an output directory keeps no lock file once
  // the command is done). Another command that opened the file just before may then lock the
  // removed file while a third locks a new one: a window of the few microseconds between the
  // removal and the close, after this command's last write.
  void remove_on_release() { remove_ = true; }

 private:
  LockFile(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::filesystem::path path_;
  bool remove_ = false;
  // The lock file as opened (st_dev, st_ino): only that file is removed on release.
  unsigned long long device_ = 0, inode_ = 0;
};

// " (pid 1234 on host)" when the file names a holder that is alive (or on another host, where
// it cannot be checked: then "(pid 1234 on other, as recorded)"); "" otherwise.
std::string live_holder(const std::filesystem::path& path);

// Whether another process holds a lock on `path` now (probed with a non-blocking lock that is
// released at once).
bool lock_is_held(const std::filesystem::path& path);

// The lock of an output directory for `obs_track run` and `obs_track table`: DIR/.obs_track.lock,
// exclusive, removed again when released. Throws LockBusy "DIR: another obs_track command is writing into it (pid ...); ..."
// when held.
LockFile lock_output_directory(const std::filesystem::path& dir);

}  // namespace obs_track::io
