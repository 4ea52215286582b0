#include "obs_track/io/spill_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <vector>

#include "obs_track/io/atomic_file.hpp"

namespace obs_track::io {
namespace {

constexpr std::size_t kBuffer = std::size_t(1) << 20;

[[noreturn]] void fail(const std::filesystem::path& directory, const char* what, int error) {
  throw WriteError("cannot keep the runs' rows in '" + directory.string() + "': " + what + " (" +
                   std::strerror(error) + ")");
}

}  // namespace

SpillFile::SpillFile(const std::filesystem::path& directory) : directory_(directory.empty() ? "." : directory) {
  std::string name = (directory_ / ".obs_track.spill.XXXXXX").string();
  std::vector<char> path(name.begin(), name.end());
  path.push_back('\0');
  fd_ = ::mkostemp(path.data(), O_CLOEXEC);
  if (fd_ < 0) fail(directory_, "cannot create a temporary file", errno);
  // Nameless from here on: nothing to clean up after a crash.
  ::unlink(path.data());
}

SpillFile::~SpillFile() {
  if (fd_ >= 0) ::close(fd_);
}

SpillFile::SpillFile(SpillFile&& other) noexcept
    : directory_(std::move(other.directory_)), fd_(other.fd_), written_(other.written_), buffer_(std::move(other.buffer_)) {
  other.fd_ = -1;
}

void SpillFile::write(std::string_view bytes) {
  buffer_.append(bytes);
  if (buffer_.size() >= kBuffer) flush();
}

void SpillFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::pwrite(fd_, buffer_.data() + done, buffer_.size() - done, static_cast<off_t>(written_ + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(directory_, "write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  written_ += buffer_.size();
  buffer_.clear();
}

void SpillFile::clear() {
  buffer_.clear();
  written_ = 0;
  if (::ftruncate(fd_, 0) != 0) fail(directory_, "cannot empty it", errno);
}

void SpillFile::read_all(const std::function<void(std::string_view)>& piece, std::size_t chunk) {
  flush();
  std::string block(chunk, '\0');
  std::size_t offset = 0;
  while (offset < written_) {
    // Whole pieces (short reads retried), so that records of a size dividing `chunk` never straddle two.
    const std::size_t want = std::min(chunk, written_ - offset);
    std::size_t got = 0;
    while (got < want) {
      const ssize_t n = ::pread(fd_, block.data() + got, want - got, static_cast<off_t>(offset + got));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(directory_, "read back failed", n < 0 ? errno : EIO);
      got += static_cast<std::size_t>(n);
    }
    piece(std::string_view(block.data(), want));
    offset += want;
  }
}

}  // namespace obs_track::io
