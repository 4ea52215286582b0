#include "obs_track/sim/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>

#include "obs_track/sim/closed_loop.hpp"

namespace obs_track {

std::vector<BatchOutcome> run_batch(const std::vector<Scenario>& runs, int jobs) {
  std::vector<BatchOutcome> out(runs.size());
  parallel_for(runs.size(), jobs, [&](std::size_t i) {
    try {
      // Statistics only: no rows are kept, so a batch's memory does not grow with run length.
      DiscardingSink rows;
      RunResult result = run_closed_loop(runs[i], rows);
      check_finite(result.metrics, result.labels.barrier_names);
      out[i].metrics = result.metrics;
      out[i].labels = std::move(result.labels);
    } catch (const std::exception& e) {
      out[i].error = e.what();
    }
  });
  return out;
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task,
                  const ThreadSpawner& spawn) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) task(i);
  };
  unsigned workers = jobs > 0 ? static_cast<unsigned>(jobs) : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min<unsigned>(workers, static_cast<unsigned>(std::max<std::size_t>(1, count)));
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) {
    try {
      pool.push_back(spawn ? spawn(worker) : std::thread(worker));
    } catch (const std::system_error&) {
      break;  // fewer threads: the ones running and this one share what is left
    }
  }
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace obs_track
