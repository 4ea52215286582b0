#include "obs_track/sweep/directory_lock.hpp"

#include <string>
#include <utility>

namespace obs_track::sweep {
namespace {

namespace fs = std::filesystem;
using io::LockFile;

fs::path shard_lock_path(const fs::path& dir, const Shard& shard) {
  return dir / ("shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".lock");
}

// Who holds DIR's sweep.lock now: the shards whose locks are held (each names itself in its
// file), else the whole sweep or collect recorded in sweep.lock, if it is alive.
std::string holders(const fs::path& dir) {
  std::string shards;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("shard-") || !name.ends_with(".lock") || !io::lock_is_held(e.path())) continue;
    shards += (shards.empty() ? "" : ", ") + name.substr(6, name.size() - 11) + io::live_holder(e.path());
  }
  if (!shards.empty()) return " (shards running: " + shards + ")";
  return io::live_holder(dir / "sweep.lock");
}

}  // namespace

void DirectoryLock::check_free(const fs::path& dir, std::optional<Shard> shard) {
  // Only lock files that exist can be held; taking and dropping the lock proves it is free.
  std::error_code error;
  if (!fs::exists(dir / "sweep.lock", error)) return;
  const bool shard_file = shard && fs::exists(shard_lock_path(dir, *shard), error);
  if (!shard_file) {
    std::optional<LockFile> sweep =
        LockFile::try_acquire(dir / "sweep.lock", shard ? LockFile::Mode::shared : LockFile::Mode::exclusive);
    if (!sweep) acquire(dir, shard);  // throws its message
    return;
  }
  acquire(dir, shard);  // both files exist: taking both (and dropping them) is the check
}

DirectoryLock DirectoryLock::acquire(const fs::path& dir, std::optional<Shard> shard) {
  fs::create_directories(dir);
  const fs::path sweep_path = dir / "sweep.lock";
  std::optional<LockFile> sweep = LockFile::try_acquire(sweep_path, shard ? LockFile::Mode::shared : LockFile::Mode::exclusive);
  if (!sweep) {
    throw LockError(dir.string() + ": in use by another obs_track sweep or collect" + holders(dir) + "; the lock " +
                    sweep_path.string() + " is released when that process ends");
  }
  if (!shard) {
    sweep->record_holder();  // exclusive: the only holder
    return DirectoryLock(std::move(*sweep), std::nullopt);
  }
  const fs::path shard_path = shard_lock_path(dir, *shard);
  std::optional<LockFile> mine = LockFile::try_acquire(shard_path, LockFile::Mode::exclusive);
  if (!mine) {
    throw LockError(dir.string() + ": shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) +
                    " is already running" + io::live_holder(shard_path) + "; the lock " + shard_path.string() +
                    " is released when that process ends");
  }
  mine->record_holder();
  return DirectoryLock(std::move(*sweep), std::move(mine));
}

}  // namespace obs_track::sweep
