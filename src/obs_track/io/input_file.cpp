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

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string too_big(std::size_t size, std::size_t max_bytes) {
  return "it is " + std::to_string(size) + " bytes or more, above the limit of " + std::to_string(max_bytes) +
         " bytes for an input file";
}

}  // namespace

std::variant<std::string, InputFileProblem> read_input_file(const std::string& path, std::size_t max_bytes) {
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) return InputFileProblem{std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return InputFileProblem{std::strerror(errno)};
  // The descriptor's own type, not the path's: nothing can swap the file in between.
  if (S_ISDIR(st.st_mode)) return InputFileProblem{"it is a directory"};
  if (!S_ISREG(st.st_mode)) return InputFileProblem{std::string("it is ") + kind_of(st.st_mode) + ", not a regular file"};
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return InputFileProblem{too_big(static_cast<std::size_t>(st.st_size), max_bytes)};
  // Sized for the file as it is now plus one byte; a file that grows while it is read is still
  // cut at the cap (one byte past it proves it).
  std::string text(static_cast<std::size_t>(st.st_size) + 1, '\0');
  std::size_t done = 0;
  for (;;) {
    if (done == text.size()) {
      if (text.size() > max_bytes) break;
      text.resize(std::min(max_bytes + 1, 2 * text.size()));
    }
    const ssize_t n = ::read(fd.get(), text.data() + done, text.size() - done);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) return InputFileProblem{std::strerror(errno)};
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  if (done > max_bytes) return InputFileProblem{too_big(done, max_bytes)};
  text.resize(done);
  return text;
}

InputFileReader::~InputFileReader() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<InputFileProblem> InputFileReader::open(const std::string& path, std::size_t max_bytes) {
  max_bytes_ = max_bytes;
  done_ = 0;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return InputFileProblem{std::strerror(errno)};
  Descriptor owned(fd);
  struct stat st {};
  if (::fstat(fd, &st) != 0) return InputFileProblem{std::strerror(errno)};
  if (S_ISDIR(st.st_mode)) return InputFileProblem{"it is a directory"};
  if (!S_ISREG(st.st_mode)) return InputFileProblem{std::string("it is ") + kind_of(st.st_mode) + ", not a regular file"};
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return InputFileProblem{too_big(static_cast<std::size_t>(st.st_size), max_bytes)};
  fd_ = ::dup(fd);  // `owned` closes its own on return
  if (fd_ < 0) return InputFileProblem{std::strerror(errno)};
  return std::nullopt;
}

std::size_t InputFileReader::read(char* out, std::size_t size, std::optional<InputFileProblem>& problem) {
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd_, out + got, size - got);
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
