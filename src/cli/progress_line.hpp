#pragma once
// The sweep's progress on stderr: "sweep: 412/1000 runs, 3 failed, 27.5 runs/s, 21 s left".
// On a terminal one line rewritten in place (at most 5 times a second); otherwise (a log file,
// a cluster job's output) a line every 5 s, so a log is not flooded. Safe to call from the
// sweep's worker threads.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace obs_track::cli {

class ProgressLine {
 public:
  // `total` runs, of which `already_done` were finished before (a resumed sweep).
  ProgressLine(std::string label, std::size_t total, std::size_t already_done, bool terminal);

  void run_finished(bool ok);
  // The last line, always printed.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string text(Clock::time_point now) const;
  void print(Clock::time_point now, bool last);

  std::mutex mutex_;
  std::string label_;
  std::size_t total_, done_, done_now_ = 0, failed_ = 0;
  bool terminal_;
  Clock::time_point start_, last_print_;
};

}  // namespace obs_track::cli
