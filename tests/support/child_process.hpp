#pragma once
// Running the obs_track executable as a child process, for the tests that need a real process:
// a SIGKILL in the middle of a run, a file-size limit on its writes.

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace obs_track::test {

struct Child {
  pid_t pid = -1;
  std::filesystem::path stderr_file;
};

struct ChildResult {
  bool exited = false;  // true: normal exit with `code`; false: killed by `signal`
  int code = -1;
  int signal = 0;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Starts OBS_TRACK_CLI with `args`; its stderr goes to `stderr_file`, stdout to /dev/null.
// `in_child` runs in the child just before exec (to set a resource limit, say).
inline Child start_cli(const std::vector<std::string>& args, const std::filesystem::path& stderr_file,
                       const std::function<void()>& in_child = {}) {
  std::vector<std::string> argv_text{OBS_TRACK_CLI};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child child{::fork(), stderr_file};
  if (child.pid == 0) {
    const int err = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    if (err < 0 || null < 0) ::_exit(127);
    ::dup2(err, 2);
    ::dup2(null, 1);
    if (in_child) in_child();
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

inline ChildResult wait_for(const Child& child) {
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  ChildResult r;
  r.exited = WIFEXITED(status);
  r.code = r.exited ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  r.err = read_text(child.stderr_file);
  return r;
}

inline ChildResult run_cli(const std::vector<std::string>& args, const std::filesystem::path& stderr_file,
                           const std::function<void()>& in_child = {}) {
  return wait_for(start_cli(args, stderr_file, in_child));
}

}  // namespace obs_track::test
