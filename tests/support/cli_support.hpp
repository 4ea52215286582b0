#pragma once
// Running the obs_track executable from a test: its exit code and what it printed, and scratch
// paths unique to the test process.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace obs_track::test {

struct CliResult {
  int code;
  std::string err;
  std::string out;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A path in the temporary directory, removed if it exists; the pid keeps ctest's parallel test
// processes apart.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("obs_track_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p;
}

// Runs `obs_track ARGS` from the source directory (so bundled scenario paths work).
inline CliResult cli(const std::string& args) {
  const std::filesystem::path out = scratch("stdout.txt"), err = scratch("stderr.txt");
  const std::string cmd = "cd '" + std::string(OBS_TRACK_SOURCE_DIR) + "' && '" + OBS_TRACK_CLI + "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err), slurp(out)};
}

}  // namespace obs_track::test
