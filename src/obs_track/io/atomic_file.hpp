#pragma once
// Writing an output file so that a reader never sees it half-written: a crash, a kill -9, a full
// disk or a sweep killed midway leaves either the old file or the new one, never a truncated mix.

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace obs_track::io {

// A file that could not be written: "cannot write 'NAME': REASON". A std::runtime_error, so a
// caller that does not care catches it as any other; one that streams a file during a run
// tells it apart from the run's own failures by its type.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file written in pieces and published at once: the pieces go to a temporary beside `path`
// (as write_file_atomic's), and commit() flushes it to the device and renames it over `path`.
// Destroyed without commit() (a failed run, an exception), it removes the temporary: `path` is
// then untouched, never half-written. Throws WriteError at the first failure, as
// write_file_atomic does.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::filesystem::path& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view contents);
  void finish();  // flushes to the device and closes; commit() then only renames
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
  bool finished_ = false;
};

// Writes `contents` to a temporary file beside `path` (".NAME.<16 hex digits>.tmp", in the same
// directory so the rename cannot cross file systems), flushes it to the device, then renames it
// over `path`. Throws std::runtime_error naming `path` and the system's reason at the first
// failure (a full disk at the write that fails; WriteError); the temporary is removed. Refuses to replace
// anything but a regular file (a device such as /dev/full, a directory, a pipe).
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// A set of files that belong together (a table and its markdown; a run's summary with its
// timeseries): all are written and flushed to temporaries first, and only when every one of
// them is complete are they renamed into place, in the order given. The last file marks the set
// complete: an old one is removed before the others are renamed, so a kill among the renames
// leaves a set without its mark, never an old mark beside new files. A failure while writing (a full disk) leaves every old file as it was and
// no temporary. Refuses, before writing anything, if any path is not a regular file.
// `before_renames`, when given, runs once every temporary is complete and the old mark removed,
// just before the renames: a member of the set that was streamed (an AtomicFileWriter) is
// committed there, so that a full disk while writing the others still leaves the old set whole.
void write_files_atomic(const std::vector<std::pair<std::filesystem::path, std::string>>& files,
                        const std::function<void()>& before_renames = {});

// Writes all of `contents` to the open descriptor `fd` and flushes it (fsync), retrying short
// writes. Throws std::runtime_error "cannot write 'NAME': write failed (REASON)" at the first
// failed call. The part of write_file_atomic that meets a full device.
void write_all_synced(int fd, std::string_view contents, const std::string& name);

}  // namespace obs_track::io
