#include "progress_line.hpp"

#include <cstdio>

namespace obs_track::cli {

ProgressLine::ProgressLine(std::string label, std::size_t total, std::size_t already_done, bool terminal)
    : label_(std::move(label)), total_(total), done_(already_done), terminal_(terminal), start_(Clock::now()),
      last_print_(start_) {}

std::string ProgressLine::text(Clock::time_point now) const {
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // The rate counts only this session's runs: skipped ones took no time.
  const double rate = elapsed > 0 ? static_cast<double>(done_now_) / elapsed : 0.0;
  char buffer[200];
  int n = std::snprintf(buffer, sizeof buffer, "%s: %zu/%zu runs, %zu failed", label_.c_str(), done_, total_, failed_);
  if (done_now_ > 0) {
    const double left = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    n += std::snprintf(buffer + n, sizeof buffer - static_cast<std::size_t>(n), ", %.1f runs/s, %.0f s %s", rate,
                       done_ == total_ ? elapsed : left, done_ == total_ ? "elapsed" : "left");
  }
  return buffer;
}

void ProgressLine::print(Clock::time_point now, bool last) {
  const std::string line = text(now);
  if (terminal_) std::fprintf(stderr, "\r%s\x1b[K%s", line.c_str(), last ? "\n" : "");
  else std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  last_print_ = now;
}

void ProgressLine::run_finished(bool ok) {
  const std::lock_guard<std::mutex> guard(mutex_);
  ++done_;
  ++done_now_;
  if (!ok) ++failed_;
  const Clock::time_point now = Clock::now();
  const auto every = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  if (now - last_print_ >= every && done_ < total_) print(now, false);
}

void ProgressLine::finish() {
  const std::lock_guard<std::mutex> guard(mutex_);
  print(Clock::now(), true);
}

}  // namespace obs_track::cli
