#pragma once
// Many independent runs over a pool of threads (a sweep, a Monte Carlo, a table). Runs own
// all their state, so they parallelise without locks; results come back in input order, so
// the output does not depend on scheduling.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/metrics.hpp"
#include "obs_track/sim/run_record.hpp"

namespace obs_track {

struct BatchOutcome {
  std::optional<RunMetrics> metrics;  // empty when the run failed
  RunLabels labels;
  std::string error;                  // why it failed
};

// jobs <= 0: one worker per hardware thread.
std::vector<BatchOutcome> run_batch(const std::vector<Scenario>& runs, int jobs);

// Calls task(i) once for every i in [0, count), on `jobs` threads (<= 0: one per hardware
// thread), each taking the next index when it is free. task must not throw; it runs
// concurrently with itself, so it may share nothing mutable without synchronising.
// A thread that cannot be created (std::system_error: the process's or the system's limit) is
// not an error: the tasks are shared by the threads that could be, the caller's among them, so
// every task still runs once. `spawn` starts one worker thread (the default: std::thread; a
// test gives one that fails).
using ThreadSpawner = std::function<std::thread(std::function<void()>)>;
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task,
                  const ThreadSpawner& spawn = {});

}  // namespace obs_track
