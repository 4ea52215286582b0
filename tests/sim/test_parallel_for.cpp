// parallel_for: every task once, on as many threads as asked or as could be created.

#include <catch2/catch.hpp>

#include <atomic>
#include <system_error>
#include <vector>

#include "obs_track/sim/batch.hpp"

using namespace obs_track;

TEST_CASE("parallel_for runs every task once, and threads that cannot be created mean fewer threads",
          "[batch][hardening]") {
  for (const int jobs : {1, 2, 8}) {
    std::vector<std::atomic<int>> done(100);
    parallel_for(done.size(), jobs, [&](std::size_t i) { ++done[i]; });
    for (const std::atomic<int>& d : done) CHECK(d == 1);
  }
  // A spawner that creates one thread and then fails as std::thread does at the process's
  // limit: no exception reaches the caller, and every task still runs once.
  std::vector<std::atomic<int>> done(1000);
  int spawned = 0;
  const ThreadSpawner failing = [&](std::function<void()> work) {
    if (spawned++ >= 1) throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    return std::thread(std::move(work));
  };
  CHECK_NOTHROW(parallel_for(done.size(), 16, [&](std::size_t i) { ++done[i]; }, failing));
  CHECK(spawned == 2);  // one made, one refused, then no more tries
  for (const std::atomic<int>& d : done) CHECK(d == 1);
}
