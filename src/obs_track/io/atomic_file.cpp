#include "obs_track/io/atomic_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>

namespace obs_track::io {
namespace {

namespace fs = std::filesystem;

// Runs of a sweep may write into one directory at once, from threads or processes: a 64-bit
// random part in the temporary's name keeps them apart without any shared state.
std::string random_suffix() {
  std::random_device device;
  const std::uint64_t value = (std::uint64_t{device()} << 32) ^ std::uint64_t{device()};
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

fs::path temporary_beside(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + "." + random_suffix() + ".tmp");
}

std::string errno_text() { return errno != 0 ? std::strerror(errno) : "unknown error"; }

// Throws with the reason, after removing the temporary so failures leave no litter.
[[noreturn]] void fail(const fs::path& path, const fs::path& temporary, const std::string& why) {
  std::error_code ignored;
  fs::remove(temporary, ignored);
  throw std::runtime_error("cannot write '" + path.string() + "': " + why);
}

void write_contents(const fs::path& path, const fs::path& temporary, std::string_view contents) {
  errno = 0;
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) fail(path, temporary, "cannot create '" + temporary.string() + "' (" + errno_text() + ")");
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.flush();
  // A full disk shows up here or at close, not at write: check both.
  if (!out) fail(path, temporary, "write failed (" + errno_text() + ")");
  out.close();
  if (!out) fail(path, temporary, "close failed (" + errno_text() + ")");
}

}  // namespace

void write_file_atomic(const fs::path& path, std::string_view contents) {
  if (path.filename().empty()) throw std::runtime_error("cannot write '" + path.string() + "': not a file name");
  const fs::path temporary = temporary_beside(path);
  write_contents(path, temporary, contents);
  std::error_code error;
  fs::rename(temporary, path, error);  // atomic replacement on POSIX file systems
  if (error) fail(path, temporary, "cannot rename '" + temporary.string() + "' over it (" + error.message() + ")");
}

}  // namespace obs_track::io
