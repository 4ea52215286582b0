#pragma once
// What the combination tests (tests/sim/test_every_combination.cpp, the team barriers' singular
// points) check at every sample of a run: every barrier's value and residual finite wherever
// the filter ran, and no sample the filter calls "inactive" (u_nom kept) where a condition is
// not met.

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>
#include <string>

#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/sim/run_record.hpp"

namespace obs_track::test {

struct SampleFaults {
  int nonfinite = 0;       // a barrier's value or residual not finite
  int inactive_unmet = 0;  // "inactive" while a barrier's condition is unmet
};

inline SampleFaults sample_faults(const std::vector<SampleRecord>& samples) {
  SampleFaults faults;
  for (const SampleRecord& s : samples) {
    if (s.filter_status == FilterStatus::off) continue;
    for (const BarrierReport& b : s.barriers) {
      if (!std::isfinite(b.value) || !std::isfinite(b.residual)) ++faults.nonfinite;
      if (s.filter_status == FilterStatus::inactive && !b.met) ++faults.inactive_unmet;
    }
  }
  return faults;
}

// How the runs of a combination test ended: a located refusal, a one-line run error, or finished.
struct Tally {
  int refused = 0, failed = 0, finished = 0;
};

// Calls run(); a RunError counts as failed once its reason is checked to be one non-empty line.
// True when the run finished.
template <class Run>
bool finished_run(Tally& tally, Run&& run) {
  try {
    run();
  } catch (const RunError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK_FALSE(what.empty());
    CHECK(what.find('\n') == std::string::npos);
    ++tally.failed;
    return false;
  }
  ++tally.finished;
  return true;
}

}  // namespace obs_track::test
