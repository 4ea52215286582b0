#include "obs_track/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace obs_track::io {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO or pipe";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

std::string too_big(std::size_t size, std::size_t max_bytes) {
  return "it is " + std::to_string(size) + " bytes or more, above the limit of " + std::to_string(max_bytes) +
         " bytes for an input file";
}

}  // namespace

std::variant<std::string, InputFileProblem> read_input_file(const std::string& path, std::size_t max_bytes) {
  InputFileReader file;
  if (std::optional<InputFileProblem> problem = file.open(path, max_bytes)) return *std::move(problem);
  // Sized for the file as it is now; one that grows while it is read is still cut at the cap.
  std::string text;
  text.reserve(file.size_when_opened());
  char block[1 << 16];
  std::optional<InputFileProblem> problem;
  while (const std::size_t got = file.read(block, sizeof block, problem)) text.append(block, got);
  if (problem) return *std::move(problem);
  return text;
}

InputFileReader::~InputFileReader() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<InputFileProblem> InputFileReader::open(const std::string& path, std::size_t max_bytes) {
  if (fd_ >= 0) ::close(fd_);
  max_bytes_ = max_bytes;
  done_ = size_ = 0;
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) return InputFileProblem{std::strerror(errno)};
  // The descriptor's own type, not the path's: nothing can swap the file in between.
  auto refuse = [&](std::string reason) {
    ::close(fd_);
    fd_ = -1;
    return InputFileProblem{std::move(reason)};
  };
  struct stat st {};
  if (::fstat(fd_, &st) != 0) return refuse(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return refuse("it is a directory");
  if (!S_ISREG(st.st_mode)) return refuse(std::string("it is ") + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return refuse(too_big(static_cast<std::size_t>(st.st_size), max_bytes));
  size_ = static_cast<std::size_t>(st.st_size);
  return std::nullopt;
}

std::size_t InputFileReader::read(char* out, std::size_t size, std::optional<InputFileProblem>& problem) {
  std::size_t got = 0;
  while (got < size) {
    // Never more than one byte past the cap: that byte proves the file grew beyond it.
    const std::size_t allowed = max_bytes_ + 1 - (done_ + got);
    const ssize_t n = ::read(fd_, out + got, std::min(size - got, allowed));
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) {
      problem = InputFileProblem{std::strerror(errno)};
      return 0;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
    // A file that grows while it is read is still cut at the cap.
    if (done_ + got > max_bytes_) {
      problem = InputFileProblem{too_big(done_ + got, max_bytes_)};
      return 0;
    }
  }
  done_ += got;
  return got;
}

}  // namespace obs_track::io
