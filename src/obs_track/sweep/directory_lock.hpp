#pragma once
// One sweep at a time per output directory. A whole sweep (and collect) takes DIR/sweep.lock
// exclusively; a shard takes it shared, so shards of one sweep run side by side, plus its own
// DIR/shard-I-of-N.lock exclusively, so the same shard cannot run twice. The locks are flock(2)
// locks: the kernel drops them when the holder exits or is killed (even by SIGKILL), so there
// is no stale lock to clean up; the lock files stay, holding the last holder's pid and host for
// the message. (flock over NFS works on Linux through its byte-range locks.)

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "obs_track/sweep/run_plan.hpp"

namespace obs_track::sweep {

class LockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DirectoryLock {
 public:
  // Creates `dir` if needed and takes its lock; throws LockError when another process holds
  // it, naming it, and std::runtime_error when the lock file cannot be opened.
  static DirectoryLock acquire(const std::filesystem::path& dir, std::optional<Shard> shard);

  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&&) = delete;
  DirectoryLock(const DirectoryLock&) = delete;
  ~DirectoryLock();

 private:
  DirectoryLock() = default;
  int sweep_fd_ = -1;
  int shard_fd_ = -1;
};

}  // namespace obs_track::sweep
