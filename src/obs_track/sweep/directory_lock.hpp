#pragma once
// One sweep at a time per output directory. A whole sweep (and collect) takes DIR/sweep.lock
// exclusively; a shard takes it shared, so shards of one sweep run side by side, plus its own
// DIR/shard-I-of-N.lock exclusively, so the same shard cannot run twice. The locks are flock(2)
// locks: the kernel drops them when the holder exits or is killed (even by SIGKILL), so there
// is no stale lock to clean up; the lock files stay, holding the last holder's pid and host for
// the message, which names only a holder that is alive: sweep.lock names the last whole sweep or
// collect (shards share it and do not write it), each shard lock its shard. (flock over NFS works
// on Linux through its byte-range locks.)

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "obs_track/io/lock_file.hpp"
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

  // acquire's check without creating anything (for --dry-run): throws the LockError acquire
  // would throw now, or nothing.
  static void check_free(const std::filesystem::path& dir, std::optional<Shard> shard);

  DirectoryLock(DirectoryLock&& other) noexcept = default;
  DirectoryLock& operator=(DirectoryLock&&) = delete;
  DirectoryLock(const DirectoryLock&) = delete;

 private:
  DirectoryLock(io::LockFile sweep, std::optional<io::LockFile> shard)
      : sweep_(std::move(sweep)), shard_(std::move(shard)) {}
  io::LockFile sweep_;
  std::optional<io::LockFile> shard_;
};

}  // namespace obs_track::sweep
