#pragma once
// An anonymous file for what a command must keep of every run until its end (a table's rows of
// each run, for its statistics and its --runs file): on disk, not in memory, so the command's
// memory does not grow with the number of seeds. It is created in the outputs' directory (the
// file system that will hold the results anyway) and its name is removed at once, so neither a
// crash, a kill nor a full disk leaves it behind: the space returns when it is closed.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace obs_track::io {

class SpillFile {
 public:
  // Throws WriteError when no file can be created in `directory`.
  explicit SpillFile(const std::filesystem::path& directory);
  ~SpillFile();
  SpillFile(SpillFile&& other) noexcept;
  SpillFile& operator=(SpillFile&&) = delete;
  SpillFile(const SpillFile&) = delete;
  SpillFile& operator=(const SpillFile&) = delete;

  // Appends (buffered). Throws WriteError (a full disk) at the write that fails.
  void write(std::string_view bytes);
  // Everything written so far, from the start, in pieces of exactly `chunk` bytes (the last
  // one shorter); may be called again (a second pass). Throws WriteError when it cannot be read back.
  void read_all(const std::function<void(std::string_view)>& piece, std::size_t chunk = std::size_t(1) << 20);
  std::size_t size() const { return written_ + buffer_.size(); }
  // Empties it for reuse (a grid point's values after another's). Throws WriteError.
  void clear();

 private:
  void flush();

  std::filesystem::path directory_;
  int fd_ = -1;
  std::size_t written_ = 0;
  std::string buffer_;
};

}  // namespace obs_track::io
