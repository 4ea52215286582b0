#pragma once
// Reading an input file (a scenario, a sweep file, the paper's values) whole, safely: only a
// regular file, and only up to a size cap, both checked on the opened descriptor before the
// first byte is read. A device (/dev/zero, /dev/urandom), a FIFO or a pipe (/dev/stdin under a
// shell pipeline) or a terminal would otherwise be read forever or block the command, and a
// multi-gigabyte file would be read into memory only to be refused later.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>

namespace obs_track::io {

// Far above any real input (the bundled scenarios are 1 to 4 kB, a sweep with ten thousand
// listed values about 100 kB), and small enough that reading and parsing it takes well under
// a second.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{4} << 20;  // 4 MiB

// The problem with an input file, as the clause after "cannot read file": "it is a FIFO (named
// pipe), not a regular file", "it is 5000000 bytes, above the limit of 4194304 bytes for an
// input file", "No such file or directory".
struct InputFileProblem {
  std::string reason;
};

// The file's bytes, or why it cannot be read. Opening does not block (O_NONBLOCK), so a FIFO
// with no writer is refused at once instead of hanging the command.
std::variant<std::string, InputFileProblem> read_input_file(const std::string& path,
                                                            std::size_t max_bytes = kMaxInputFileBytes);

// The same file read in pieces, for one too large to hold (a sweep's plan.csv of ten million
// runs): opened and checked (regular, within `max_bytes`, on the descriptor), then read on
// demand, and refused (a problem from read()) past `max_bytes`. read_input_file is this, read
// to the end.
class InputFileReader {
 public:
  InputFileReader() = default;
  ~InputFileReader();
  InputFileReader(const InputFileReader&) = delete;
  InputFileReader& operator=(const InputFileReader&) = delete;
  // nullopt when the file is open for reading; else why it cannot be read.
  std::optional<InputFileProblem> open(const std::string& path, std::size_t max_bytes);
  // Up to `size` bytes into `out` (fewer only at the end); 0 at the end. A problem (a read
  // error, the cap passed) is returned through `problem` with 0.
  std::size_t read(char* out, std::size_t size, std::optional<InputFileProblem>& problem);
  // Its size when opened (fstat), for sizing a buffer.
  std::size_t size_when_opened() const { return size_; }

 private:
  int fd_ = -1;
  std::size_t max_bytes_ = 0, done_ = 0, size_ = 0;
};

}  // namespace obs_track::io
